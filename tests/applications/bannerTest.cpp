// What every application prints: -help with its options and dictionaries,
// the start banner, the backend line of the solver, and the closing
// "ExecutionTime = ... ClockTime = ..." and "End".
#include "appTestSupport.H"
#include <gtest/gtest.h>
#include <regex>

using namespace sph::test;

namespace
{
void expectHelp(const std::string& exe, const std::vector<std::string>& pieces)
{
    CaseCopy scratch(testCase("freeFall"), "help");
    const AppResult r = runApp(exe, {"-help"}, scratch.dir(), "help");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("Usage: "), std::string::npos) << r.out;
    for (const std::string& p : pieces) EXPECT_NE(r.out.find(p), std::string::npos) << "'" << p << "' not in:\n" << r.out;
    EXPECT_EQ(r.out.find("Build :"), std::string::npos) << "-help printed the banner:\n" << r.out;
    EXPECT_EQ(r.err, "");
}

void expectBannerAndEnd(const AppResult& r, const std::string& app, const std::string& caseDir)
{
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    for (const std::string& line : {"  " + app + ": ", std::string("  Build : sphFsiFoam suite "),
                                    "  Exec  : " + std::string("/"), std::string("  Date  : "),
                                    std::string("  Host  : "), "  Case  : " + caseDir + "\n"})
        EXPECT_NE(r.out.find(line), std::string::npos) << "'" << line << "' not in:\n" << r.out;
    EXPECT_TRUE(std::regex_search(r.out, std::regex("  Date  : [0-9]{4}-[0-9]{2}-[0-9]{2} [0-9]{2}:[0-9]{2}:[0-9]{2}\n")))
        << r.out;
    EXPECT_TRUE(std::regex_search(r.out, std::regex("\nExecutionTime = [0-9]+\\.[0-9]{2} s  ClockTime = [0-9]+ s\n\nEnd\n\n$")))
        << r.out;
    EXPECT_EQ(r.err, "");
}
}

TEST(Help, sphFsiFoamListsOptionsAndDictionaries)
{
    expectHelp(SPH_FSI_FOAM_EXE, {"-case <dir>", "-device <auto|cpu|gpu>", "-benchmark <N>", "-help", "Reads:",
                                  "system/controlDict", "system/sphSchemes", "system/blockParticlesDict",
                                  "constant/physicalProperties", "particles.h5"});
}

TEST(Help, blockParticlesListsOptionsAndDictionaries)
{
    expectHelp(SPH_BLOCK_PARTICLES_EXE, {"-case <dir>", "-help", "Reads:", "system/blockParticlesDict",
                                         "constant/physicalProperties", "system/sphSchemes"});
}

TEST(Help, sphDictionaryListsOptions)
{
    expectHelp(SPH_DICTIONARY_EXE, {"-case <dir>", "-entry <a/b>", "-value", "-set <value>", "-add <value>",
                                    "-remove", "-expand", "-keywords", "-help"});
}

TEST(Banner, everyApplicationPrintsBannerAndEnd)
{
    CaseCopy c(testCase("freeFall"), "freeFall");
    expectBannerAndEnd(c.blockParticles(), "blockParticles", c.str());
    const AppResult solver = c.sphFsiFoam();
    expectBannerAndEnd(solver, "sphFsiFoam", c.str());
    EXPECT_TRUE(std::regex_search(solver.out, std::regex("\nBackend : cpu \\(OpenMP, [1-9][0-9]* threads?\\)\n")))
        << solver.out;
    // sphDictionary prints the banner when it edits a file
    expectBannerAndEnd(runApp(SPH_DICTIONARY_EXE,
                              {"system/controlDict", "-case", c.str(), "-entry", "endTime", "-set", "0.2"},
                              c.dir(), "dict"),
                       "sphDictionary", c.str());
}
