// Bad input ends every application with exit code 1 and a message naming the
// file and line (or the option), never with a crash, and leaves no partial
// output behind.
#include "appTestSupport.H"
#include <gtest/gtest.h>
#include <filesystem>

namespace fs = std::filesystem;
using namespace sph::test;

namespace
{
// 1-based line of the first line of file that starts with prefix
int lineStarting(const fs::path& file, const std::string& prefix)
{
    const std::string text = readText(file);
    int line = 1;
    for (std::size_t at = 0; at < text.size(); ++line)
    {
        if (text.compare(at, prefix.size(), prefix) == 0) return line;
        const std::size_t nl = text.find('\n', at);
        if (nl == std::string::npos) break;
        at = nl + 1;
    }
    ADD_FAILURE() << "no line starting with '" << prefix << "' in " << file;
    return 0;
}

// exit code 1, every piece in stderr, no "End", no crash
void expectFatal(const AppResult& r, const std::vector<std::string>& pieces)
{
    EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
    for (const std::string& p : pieces) EXPECT_NE(r.err.find(p), std::string::npos) << "'" << p << "' not in:\n" << r.err;
    EXPECT_NE(r.err.find("FATAL ERROR"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("\nEnd\n"), std::string::npos) << r.out;
}

class ErrorExit : public ::testing::Test
{
protected:
    CaseCopy c{testCase("freeFall"), "freeFall"};
    void SetUp() override { ASSERT_EQ(c.blockParticles().exitCode, 0); }
    // the run failed before writing anything
    void expectNothingWritten() const
    {
        EXPECT_EQ(c.times(), std::vector<std::string>{"0"});
        EXPECT_EQ(c.tempFiles(), std::vector<std::string>{});
    }
};
}

TEST_F(ErrorExit, misspelledControlDictKeywordNamesFileAndLine)
{
    c.replace("system/controlDict", "endTime ", "endTme  ");
    const int line = lineStarting(c / "system/controlDict", "endTme");
    expectFatal(c.sphFsiFoam(), {"did you mean 'endTime'", "system/controlDict:" + std::to_string(line)});
    expectNothingWritten();
}

TEST_F(ErrorExit, unknownCourantSoundSpeedListsTheValidOnes)
{
    writeText(c / "system/controlDict", readText(c / "system/controlDict") + "courantSoundSpeed fastest;\n");
    const int line = lineStarting(c / "system/controlDict", "courantSoundSpeed");
    expectFatal(c.sphFsiFoam(), {"courantSoundSpeed", "reference", "local", "system/controlDict:" + std::to_string(line)});
    expectNothingWritten();
}

TEST_F(ErrorExit, gravityAlongAPeriodicAxisIsRefused)
{
    c.replace("system/blockParticlesDict", "    max (2 2 1);", "    max (2 2 1);\n    periodic (z);");
    const int line = lineStarting(c / "constant/physicalProperties", "gravity");
    expectFatal(c.sphFsiFoam(), {"gravity has a component along the periodic axis z",
                                 "constant/physicalProperties:" + std::to_string(line)});
    expectNothingWritten();
}

// a period of 3 dp along x: above the support 2h = 2.6 dp, below the 3.6 dp
// a solid's springs need across a periodic face
TEST_F(ErrorExit, aPeriodTooShortForASolidsSpringsIsRefused)
{
    c.replace("system/blockParticlesDict", "    min (-1 -1 -2);\n    max (2 2 1);",
              "    min (0 -1 -2);\n    max (0.3 2 1);\n    periodic (x);");
    c.replace("constant/physicalProperties", "    water { type fluid; rho 1000; c0 10; }",
              "    water { type fluid; rho 1000; c0 10; }\n    rubber { type solid; rho 1000; E 1e6; nu 0.3; }");
    const int line = lineStarting(c / "system/blockParticlesDict", "    periodic");
    expectFatal(c.sphFsiFoam(), {"must exceed twice the solid's spring radius", "periodic",
                                 "system/blockParticlesDict:" + std::to_string(line)});
    expectNothingWritten();
}

TEST_F(ErrorExit, misspelledSphSchemesKeywordNamesFileAndLine)
{
    writeText(c / "system/sphSchemes", readText(c / "system/sphSchemes") + "hOverdp 1.3;\n");
    const int line = lineStarting(c / "system/sphSchemes", "hOverdp");
    expectFatal(c.sphFsiFoam(), {"did you mean 'hOverDp'", "system/sphSchemes:" + std::to_string(line)});
    expectNothingWritten();
}

TEST_F(ErrorExit, unknownFluidTypeListsTheValidOnes)
{
    c.replace("system/sphSchemes", "freeFall;", "freefall;");
    const int line = lineStarting(c / "system/sphSchemes", "    type");
    expectFatal(c.sphFsiFoam(), {"'freefall'", "freeFall weaklyCompressible", "did you mean 'freeFall'",
                                 "system/sphSchemes:" + std::to_string(line)});
    expectNothingWritten();
}

TEST_F(ErrorExit, misspelledBlockParticlesKeywordLeavesNoState)
{
    fs::remove_all(c / "0");
    fs::remove(c / "freeFall.xdmf");
    c.replace("system/blockParticlesDict", "dp ", "dq ");
    const int line = lineStarting(c / "system/blockParticlesDict", "dq");
    expectFatal(c.blockParticles(), {"did you mean 'dp'", "system/blockParticlesDict:" + std::to_string(line)});
    EXPECT_FALSE(fs::exists(c / "0/particles.h5"));
    EXPECT_FALSE(fs::exists(c / "freeFall.xdmf"));
    EXPECT_EQ(c.tempFiles(), std::vector<std::string>{});
}

TEST_F(ErrorExit, missingCaseDirectoryIsNamed)
{
    const std::string missing = (c / "noSuchCase").string();
    expectFatal(runApp(SPH_FSI_FOAM_EXE, {"-case", missing}, c.dir(), "solver"), {missing});
    expectFatal(runApp(SPH_BLOCK_PARTICLES_EXE, {"-case", missing}, c.dir(), "blocks"), {missing});
    EXPECT_FALSE(fs::exists(missing));
}

TEST_F(ErrorExit, solverBeforeBlockParticlesSaysWhatToRun)
{
    fs::remove_all(c / "0");
    expectFatal(c.sphFsiFoam(), {"run blockParticles first"});
    EXPECT_EQ(c.times(), std::vector<std::string>{});
}

TEST_F(ErrorExit, gpuOnACpuOnlyBuildIsRefused)
{
#ifdef SPH_HAVE_CUDA
    GTEST_SKIP() << "built with the CUDA backend";
#endif
    expectFatal(c.sphFsiFoam({"-device", "gpu"}), {"-device gpu", "no CUDA backend"});
    expectNothingWritten();
}

TEST_F(ErrorExit, badDeviceAndBenchmarkValuesAreRefused)
{
    expectFatal(c.sphFsiFoam({"-device", "tpu"}), {"-device must be auto, cpu or gpu, not 'tpu'"});
    expectFatal(c.sphFsiFoam({"-benchmark", "ten"}), {"-benchmark", "'ten'"});
    expectFatal(c.sphFsiFoam({"-benchmark", "0"}), {"-benchmark needs a whole number of steps > 0"});
    expectFatal(c.sphFsiFoam({"-benchmark", "-3"}), {"-benchmark needs a whole number of steps > 0"});
    expectFatal(c.sphFsiFoam({"-benchmark", "2.5"}), {"-benchmark needs a whole number of steps > 0", "'2.5'"});
    expectFatal(c.sphFsiFoam({"-benchmark"}), {"-benchmark needs an argument"});
    expectNothingWritten();
}

TEST_F(ErrorExit, unknownOptionListsTheValidOnes)
{
    expectFatal(c.sphFsiFoam({"-bogus"}), {"unknown option '-bogus'", "-device", "-benchmark"});
    expectFatal(c.blockParticles({"-bogus"}), {"unknown option '-bogus'", "-case -help"});
    expectFatal(runApp(SPH_DICTIONARY_EXE, {(c / "system/controlDict").string(), "-bogus"}, c.dir(), "dict"),
                {"unknown option '-bogus'", "-expand"});
    expectNothingWritten();
}
