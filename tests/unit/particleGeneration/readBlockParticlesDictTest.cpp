// Reading system/blockParticlesDict (+ constant/physicalProperties,
// system/sphSchemes) of a case written into a temporary directory, and the
// file:line of geometry and keyword errors.
#include "particleGeneration/generateParticles.H"
#include "particleGeneration/readBlockParticlesDict.H"
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace sph;
namespace fs = std::filesystem;

namespace
{
const char* const properties = R"(materials
{
    water { type fluid; rho 1000; c0 20; mu 1e-3; }
    rubber { type solid; rho 1100; E 12e6; nu 0.45; }
}
gravity (0 0 -9.81);
)";

// line numbers below are those of this text (1-based)
const char* const blocks = R"(dp #eval{ 0.2 / 2 };
domain { min (-1 -1 -1); max (2 2 2); }
fluid
{
    column { min (0 0 0); max (0.5 1 0.5); material water; }
}
walls
{
    tank { type box; min (0 0 0); max (1 1 1); openTop yes; }
}
solids
{
    gate { min (0.5 0 0); max (0.6 1 0.8); material rubber;
        clamped { min (0.5 0 0.7); max (0.6 1 0.8); }
        traction { push { min (0.5 0 0); max (0.6 1 0.1); stress (1e3 0 0); rampTime 0.5; } }
    }
}
voids { notch { min (0.5 0.44 0.3); max (0.6 0.46 0.4); } }
probes { tip { position (0.55 0.47 0.05); body gate; } }
)";

class CaseDir : public ::testing::Test
{
protected:
    fs::path dir;
    void SetUp() override
    {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir = fs::temp_directory_path() /
              ("blockParticlesTest-" + std::to_string(getpid()) + "-" + info->name());
        fs::remove_all(dir);
        fs::create_directories(dir / "system");
        fs::create_directories(dir / "constant");
        write("constant/physicalProperties", properties);
        write("system/blockParticlesDict", blocks);
    }
    void TearDown() override { fs::remove_all(dir); }
    void write(const std::string& rel, const std::string& text) { std::ofstream(dir / rel) << text; }
    std::string path(const std::string& rel) const { return (dir / rel).string(); }
    // blocks with line 'line' (1-based) replaced by 'text'
    void writeBlocksWithLine(int line, const std::string& text)
    {
        std::string out, s = blocks;
        int n = 1;
        for (std::size_t a = 0; a < s.size();)
        {
            const std::size_t b = s.find('\n', a);
            out += (n == line ? text : s.substr(a, b - a)) + "\n";
            a = b + 1;
            ++n;
        }
        write("system/blockParticlesDict", out);
    }
    FatalError errorOfCase() const
    {
        try { generateParticles(readBlockParticlesDict(dir.string())); }
        catch (const FatalError& e) { return e; }
        ADD_FAILURE() << "expected a FatalError";
        return FatalError("", "");
    }
    void expectErrorAt(const std::string& file, int line, const std::string& words) const
    {
        const FatalError e = errorOfCase();
        EXPECT_NE(e.where().file.find(file), std::string::npos) << e.where().file;
        EXPECT_EQ(e.where().firstLine, line) << e.what();
        EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
};
}

TEST_F(CaseDir, readsEveryBlockAndMaterial)
{
    write("system/sphSchemes", "hOverDp 1.5;\n");
    const BlockParticlesSpec s = readBlockParticlesDict(dir.string());
    EXPECT_DOUBLE_EQ(s.dp, 0.1);
    EXPECT_DOUBLE_EQ(s.hOverDp, 1.5);
    EXPECT_DOUBLE_EQ(s.gravity.z, -9.81);
    ASSERT_EQ(s.materials.size(), 2u);
    EXPECT_EQ(s.materials[0].name, "water");
    EXPECT_EQ(s.materials[0].type, MaterialType::fluid);
    EXPECT_DOUBLE_EQ(s.materials[0].c0, 20);
    EXPECT_DOUBLE_EQ(s.materials[0].mu, 1e-3);
    EXPECT_EQ(s.materials[1].type, MaterialType::solid);
    EXPECT_DOUBLE_EQ(s.materials[1].E, 12e6);
    EXPECT_DOUBLE_EQ(s.materials[1].nu, 0.45);
    ASSERT_EQ(s.fluids.size(), 1u);
    EXPECT_DOUBLE_EQ(s.fluids[0].box.max.x, 0.5);
    ASSERT_EQ(s.walls.size(), 1u);
    EXPECT_TRUE(s.walls[0].openTop);
    EXPECT_EQ(s.walls[0].layers, 0);
    ASSERT_EQ(s.solids.size(), 1u);
    ASSERT_EQ(s.solids[0].clamped.size(), 1u);
    ASSERT_EQ(s.solids[0].traction.size(), 1u);
    EXPECT_EQ(s.solids[0].traction[0].name, "push");
    EXPECT_DOUBLE_EQ(s.solids[0].traction[0].stress[0], 1e3);
    EXPECT_DOUBLE_EQ(s.solids[0].traction[0].rampTime, 0.5);
    ASSERT_EQ(s.voids.size(), 1u);
    ASSERT_EQ(s.probes.size(), 1u);
    EXPECT_EQ(s.probes[0].body, "gate");

    const GeneratedCase g = generateParticles(s);
    ASSERT_EQ(g.bodies.size(), 3u);
    EXPECT_EQ(g.bodies[0].particles, 5u * 10u * 5u - 0u);      // gate is outside the column
    EXPECT_EQ(g.bodies[1].particles, 16u * 16u * 13u - 1000u);  // 3 layers (ceil(2 * 1.5))
    EXPECT_EQ(g.bodies[2].particles, 1u * 10u * 8u - 1u);       // one particle in the notch
    EXPECT_EQ(g.bodies[2].clamped, 10u);
    EXPECT_EQ(g.bodies[2].traction[0].particles, 10u);
    EXPECT_EQ(g.voids[0].removed, 1u);
    EXPECT_NEAR(g.probes[0].position.y, 0.45, 1e-9);
}

TEST_F(CaseDir, readsTheInitialVelocityOfASolid)
{
    writeBlocksWithLine(15, "        traction { push { min (0.5 0 0); max (0.6 1 0.1); stress (1e3 0 0); rampTime 0.5; } }\n"
                            "        initialVelocity { type uniform; value (0 0 #eval{ 0.2 / 2 }); }");
    const BlockParticlesSpec s = readBlockParticlesDict(dir.string());
    ASSERT_EQ(s.solids.size(), 1u);
    EXPECT_EQ(s.solids[0].initialVelocity.type, "uniform");
    EXPECT_EQ(s.solids[0].initialVelocity.where.firstLine, 16);
    const GeneratedCase g = generateParticles(s);
    EXPECT_EQ(g.bodies[2].initialVelocity, "uniform (0 0 0.1) m/s");
    const std::size_t n = g.particles.count();
    const real* v = g.particles.get<real>(fieldName::velocity);
    const auto* body = g.particles.get<std::int32_t>(fieldName::body);
    const auto* tag = g.particles.get<std::int32_t>(fieldName::tag);
    for (std::size_t i = 0; i < n; ++i)
        EXPECT_EQ(v[2 * n + i], body[i] == 2 && !(tag[i] & tagClamped) ? real(0.1) : real(0));
}

TEST_F(CaseDir, unknownInitialVelocityTypeListsTheValidOnes)
{
    writeBlocksWithLine(15, "        initialVelocity { type bending; }");
    expectErrorAt("blockParticlesDict", 15, "valid choices: cantileverBendingMode uniform");
}

TEST_F(CaseDir, misspelledKeywordSuggestsTheRightOne)
{
    writeBlocksWithLine(5, "    column { min (0 0 0); max (0.5 1 0.5); materail water; }");
    const FatalError e = errorOfCase();
    EXPECT_NE(e.where().file.find("blockParticlesDict"), std::string::npos);
    EXPECT_EQ(e.where().firstLine, 5);
    EXPECT_NE(std::string(e.what()).find("materail"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("did you mean 'material'"), std::string::npos) << e.what();
}

TEST_F(CaseDir, misspelledTopLevelKeyword)
{
    writeBlocksWithLine(11, "solid");
    const FatalError e = errorOfCase();
    EXPECT_EQ(e.where().firstLine, 11);
    EXPECT_NE(std::string(e.what()).find("did you mean 'solids'"), std::string::npos) << e.what();
}

TEST_F(CaseDir, minNotBelowMaxIsReportedAtTheBlock)
{
    writeBlocksWithLine(5, "    column { min (0 0 0); max (0.5 0 0.5); material water; }");
    expectErrorAt("blockParticlesDict", 5, "fluid block 'column': 'min' (0 0 0) must be below 'max'");
}

TEST_F(CaseDir, nonPositiveDpIsReportedAtDp)
{
    writeBlocksWithLine(1, "dp #eval{ 0.1 - 0.1 };");
    expectErrorAt("blockParticlesDict", 1, "'dp'");
}

TEST_F(CaseDir, unknownMaterialIsReportedAtItsEntry)
{
    writeBlocksWithLine(5, "    column { min (0 0 0); max (0.5 1 0.5);\n material watr; }");
    expectErrorAt("blockParticlesDict", 6, "unknown 'material' watr; fluid materials in constant/physicalProperties: water");
}

TEST_F(CaseDir, blockOutsideDomain)
{
    writeBlocksWithLine(2, "domain { min (-1 -1 -1); max (0.4 2 2); }");
    expectErrorAt("blockParticlesDict", 13, "solid block 'gate' (0.5 0 0) - (0.6 1 0.8) lies outside the domain");
}

TEST_F(CaseDir, bodyWithNoParticles)
{
    writeBlocksWithLine(18, "voids { all { min (0.5 0 0); max (0.6 1 0.8); } }");
    expectErrorAt("blockParticlesDict", 13, "solid block 'gate' has no particles");
}

TEST_F(CaseDir, overlappingSolids)
{
    writeBlocksWithLine(16, "    }\n    gate2 { min (0.55 0 0); max (0.65 1 0.8); material rubber; }");
    expectErrorAt("blockParticlesDict", 17, "solid block 'gate2' overlaps solid block 'gate'");
}

TEST_F(CaseDir, badLayers)
{
    writeBlocksWithLine(9, "    tank { type box; min (0 0 0); max (1 1 1); layers 0; }");
    expectErrorAt("blockParticlesDict", 9, "'layers'");
}

TEST_F(CaseDir, fluidMaterialWithoutSoundSpeed)
{
    write("constant/physicalProperties", "materials\n{\n    water { type fluid; rho 1000; }\n"
                                         "    rubber { type solid; rho 1100; }\n}\n");
    expectErrorAt("physicalProperties", 3, "'c0'");
}

TEST_F(CaseDir, missingPhysicalProperties)
{
    fs::remove(dir / "constant/physicalProperties");
    const FatalError e = errorOfCase();
    EXPECT_NE(std::string(e.what()).find("physicalProperties"), std::string::npos) << e.what();
}

TEST_F(CaseDir, periodicAxesAreReadAndCheckedAtTheDomain)
{
    // the domain's y extent, 1 m = 10 dp, is the period; the tank's walls
    // across it lie outside the domain and are not made, without a warning
    writeBlocksWithLine(2, "domain { min (-1 0 -1); max (2 1 2); periodic (y); }");
    const BlockParticlesSpec spec = readBlockParticlesDict(dir.string());
    EXPECT_EQ(spec.periodic, 2u);
    const GeneratedCase g = generateParticles(spec);
    EXPECT_EQ(g.periodic, 2u);
    for (const std::string& w : g.warnings) EXPECT_EQ(w.find("wall block"), std::string::npos) << w;

    writeBlocksWithLine(2, "domain { min (-1 0 -1); max (2 1 2); periodic (y w); }");
    expectErrorAt("blockParticlesDict", 2, "'periodic' lists axes among x y z");
    writeBlocksWithLine(2, "domain { min (-1 0 -1); max (2 1 2); periodic (y y); }");
    expectErrorAt("blockParticlesDict", 2, "axis 'y' is listed twice");
    writeBlocksWithLine(2, "domain { min (-1 0 -1); max (2 1.05 2); periodic (y); }");
    expectErrorAt("blockParticlesDict", 2, "the period along y (1.05 m, from 'min' to 'max') must be a whole number of dp");
    writeBlocksWithLine(2, "domain { min (-1 0 -1); max (2 0.2 2); periodic (y); }");
    expectErrorAt("blockParticlesDict", 2, "the period along y (0.2 m) must exceed the kernel support 2h = 0.26 m");
}
