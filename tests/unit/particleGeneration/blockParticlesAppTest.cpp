// The blockParticles executable on a small case: report, state file, ParaView
// index, and exit code 1 with the located message on bad input.
#include "caseIO/stateFile.H"
#include "sphCore/particleKind.H"
#include <gtest/gtest.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace sph;

namespace
{
struct AppRun
{
    int exitCode;
    std::string output;  // stdout and stderr
};

AppRun runBlockParticles(const fs::path& caseDir)
{
    const std::string cmd = std::string(SPH_BINARY_DIR) + "/bin/blockParticles -case " + caseDir.string() + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    AppRun r{-1, ""};
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) r.output.append(buf, n);
    const int status = pclose(p);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

class AppCase : public ::testing::Test
{
protected:
    fs::path dir;
    void SetUp() override
    {
        dir = fs::temp_directory_path() /
              ("blockParticlesApp-" + std::to_string(getpid()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir);
        fs::create_directories(dir / "system");
        fs::create_directories(dir / "constant");
        write("constant/physicalProperties",
              "gravity (0 0 -10);\nmaterials\n{\n    water { type fluid; rho 1000; c0 10; }\n"
              "    glass { type solid; rho 2500; E 1e6; nu 0; }\n}\n");
        write("system/blockParticlesDict",
              "dp 0.1;\n"
              "domain { min (-1 -1 -1); max (2 2 2); }\n"
              "fluid { column { min (0 0 0); max (0.5 1 1); material water; } }\n"
              "walls { tank { min (0 0 0); max (1 1 1.2); openTop yes; layers 2; } }\n"
              "solids { plate { min (0.8 0 0); max (1 1 0.5); material glass;\n"
              "    clamped { min (0.8 0 0); max (1 1 0.1); }\n"
              "    traction { side { min (0.9 0 0.4); max (1 1 0.5); stress (-5 0 0); rampTime 0.25; } } } }\n");
    }
    void TearDown() override { fs::remove_all(dir); }
    void write(const std::string& rel, const std::string& text) { std::ofstream(dir / rel) << text; }
};
}

TEST_F(AppCase, writesStateAndIndex)
{
    const AppRun r = runBlockParticles(dir);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("    fluid             500"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("    solid             100"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("Estimated device memory"), std::string::npos) << r.output;
    // acoustic limit 0.25 h / c_max, c_max = glass P-wave speed sqrt(1e6/2500) = 20 m/s > c0 = 10
    EXPECT_NE(r.output.find("Largest stable time step: 0.001625 s"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("\nEnd\n"), std::string::npos);
    ASSERT_TRUE(fs::exists(dir / ("0/particles.h5")));
    EXPECT_TRUE(fs::exists(dir / (dir.filename().string() + ".xdmf")));

    StateMetadata meta;
    const ParticleFields s = readState((dir / "0/particles.h5").string(), &meta);
    // walls: 14 x 14 x 14 outer sites (open top: 12 + 2 below) minus the 10 x 10 x 12 inside
    EXPECT_EQ(s.count(), 500u + 100u + (14u * 14u * 14u - 10u * 10u * 12u));
    EXPECT_TRUE(s.has("tractionStress"));
    EXPECT_EQ(meta.attributes.at("bodies"), "column tank plate");
    EXPECT_EQ(meta.attributes.at("bodyKinds"), "fluid wall solid");
    EXPECT_EQ(meta.attributes.at("materials"), "water glass");
    EXPECT_EQ(meta.attributes.at("tractionZone.plate.side"), "-5 0 0 0.25");
    const auto* kind = s.get<std::int8_t>("kind");
    const auto* tag = s.get<std::int32_t>("tag");
    std::size_t clamped = 0;
    for (std::size_t i = 0; i < s.count(); ++i)
        if (tag[i] & tagClamped)
        {
            ++clamped;
            EXPECT_EQ(kind[i], std::int8_t(ParticleKind::solid));
        }
    EXPECT_EQ(clamped, 20u);
}

TEST_F(AppCase, badGeometryExitsWithLocatedMessage)
{
    write("system/blockParticlesDict",
          "dp 0.1;\ndomain { min (-1 -1 -1); max (2 2 2); }\n"
          "fluid { column { min (0 0 0); max (0.5 1 1); material oil; } }\n");
    const AppRun r = runBlockParticles(dir);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("unknown 'material' oil"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("blockParticlesDict:3"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "0/particles.h5"));
}
