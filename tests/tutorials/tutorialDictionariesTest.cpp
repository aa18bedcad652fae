// Smoke test of the tutorials: in every tutorial directory with an Allrun,
// every dictionary of system/ and constant/ parses and expands with
// sphDictionary -expand (#includeEtc, $variables, #eval, #remove).
#include "appTestSupport.H"
#include <gtest/gtest.h>
#include <filesystem>

namespace fs = std::filesystem;
using namespace sph::test;

TEST(Tutorials, everyDictionaryOfEveryTutorialExpands)
{
    std::vector<fs::path> tutorials;
    for (const auto& e : fs::directory_iterator(SPH_TUTORIALS_DIR))
        if (fs::is_regular_file(e.path() / "Allrun")) tutorials.push_back(e.path());
    ASSERT_FALSE(tutorials.empty()) << "no tutorial of " << SPH_TUTORIALS_DIR << " has an Allrun";

    CaseCopy logs(fs::path(SPH_APP_TEST_CASES) / "freeFall", "logs");
    int parsed = 0;
    for (const fs::path& t : tutorials)
        for (const char* sub : {"system", "constant"})
        {
            if (!fs::is_directory(t / sub)) continue;
            for (const auto& f : fs::directory_iterator(t / sub))
            {
                if (!f.is_regular_file()) continue;
                SCOPED_TRACE(f.path().string());
                const AppResult r = runApp(SPH_DICTIONARY_EXE, {f.path().string(), "-expand"}, logs.dir(),
                                           "dict" + std::to_string(parsed++));
                EXPECT_EQ(r.exitCode, 0) << r.err;
                EXPECT_EQ(r.err, "");
                EXPECT_NE(r.out.find(';'), std::string::npos) << "empty expansion:\n" << r.out;
            }
        }
    EXPECT_GE(parsed, 4 * int(tutorials.size()));
}
