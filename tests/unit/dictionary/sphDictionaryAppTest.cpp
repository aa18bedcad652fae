// The sphDictionary utility: printing, -value, -keywords, -expand, in-place
// -set/-add/-remove, and exit code 1 with the error on stderr.
#include "dictionaryTestSupport.H"
#include <gtest/gtest.h>
#include <cstdlib>
#include <sys/wait.h>

using namespace sph;
using namespace sph::test;

namespace
{
struct Result
{
    int code;
    std::string out, err;
};

Result run(const TempDir& dir, const std::string& arguments)
{
    const std::string out = dir.path() + "/stdout", err = dir.path() + "/stderr";
    const std::string command = "cd '" + dir.path() + "' && '" SPH_DICTIONARY_EXE "' " + arguments + " >'" + out +
                                "' 2>'" + err + "'";
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readText(out), readText(err)};
}

const char* caseFile = "FoamFile\n{\n    object properties;\n}\n#include \"common\"\nsolid\n{\n    E 1e9;\n"
                       "    h #eval{ 2 * $dp };\n}\n";
}

TEST(SphDictionaryApp, valueKeywordsAndExpand)
{
    TempDir dir;
    dir.write("constant/common", "dp 0.5;\n");
    dir.write("constant/properties", caseFile);
    Result r = run(dir, "constant/properties -entry solid/h -value");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out, "1\n");
    r = run(dir, "constant/properties -entry solid/E");
    EXPECT_EQ(r.out, "E 1e9;\n");
    r = run(dir, "constant/properties -keywords");
    EXPECT_EQ(r.out, "dp\nsolid\n");
    r = run(dir, "constant/properties -entry solid -keywords");
    EXPECT_EQ(r.out, "E\nh\n");
    r = run(dir, "constant/properties -expand");
    EXPECT_EQ(r.code, 0);
    EXPECT_EQ(r.out, Dictionary::readFile(dir.path() + "/constant/properties").toString());
    EXPECT_TRUE(contains(r.out, "h               1;"));
    r = run(dir, "properties -case constant -entry FoamFile/object -value");
    EXPECT_EQ(r.out, "properties\n");
}

TEST(SphDictionaryApp, editsInPlaceKeepingTheHeader)
{
    TempDir dir;
    dir.write("constant/common", "dp 0.5;\n");
    const std::string f = dir.write("constant/properties", caseFile);
    Result r = run(dir, "constant/properties -entry solid/E -set 2e9");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "Set solid/E in constant/properties"));
    r = run(dir, "constant/properties -entry solid/nu -add 0.25");
    EXPECT_EQ(r.code, 0) << r.err;
    r = run(dir, "constant/properties -entry dp -remove");
    EXPECT_EQ(r.code, 0) << r.err;
    const Dictionary d = Dictionary::readFile(f);
    ASSERT_NE(d.header(), nullptr);
    EXPECT_EQ(d.header()->getWord("object"), "properties");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"solid"}));
    EXPECT_EQ(d.subDict("solid").getScalar("E"), 2e9);
    EXPECT_EQ(d.subDict("solid").getScalar("nu"), 0.25);
    EXPECT_EQ(d.subDict("solid").getScalar("h"), 1);
    r = run(dir, "constant/properties -entry solid/nu -add 0.3");
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(contains(r.err, "Entry exists"));
    EXPECT_EQ(Dictionary::readFile(f).subDict("solid").getScalar("nu"), 0.25);
}

TEST(SphDictionaryApp, errorsExitWithCodeOne)
{
    TempDir dir;
    dir.write("constant/common", "dp 0.5;\n");
    dir.write("constant/properties", caseFile);
    Result r = run(dir, "constant/properties -entry solid/EE -value");
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.out, "");
    EXPECT_TRUE(contains(r.err, "keyword 'EE' is missing in dictionary 'solid' of constant/properties; did you mean 'E'?"))
        << r.err;
    EXPECT_TRUE(contains(r.err, "constant/properties:6-10")) << r.err;
    EXPECT_EQ(run(dir, "constant/none").code, 1);
    EXPECT_EQ(run(dir, "constant/properties -bogus").code, 1);
    EXPECT_EQ(run(dir, "-entry a").code, 1);
    EXPECT_EQ(run(dir, "constant/properties -value").code, 1);
    dir.write("bad", "a 1;\nb 2\n");
    r = run(dir, "bad");
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(contains(r.err, "bad:2-3")) << r.err;
    r = run(dir, "-help");
    EXPECT_EQ(r.code, 0);
    EXPECT_TRUE(contains(r.out, "-entry <a/b>"));
}
