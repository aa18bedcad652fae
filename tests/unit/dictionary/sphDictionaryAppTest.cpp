// The sphDictionary utility: printing, -value, -keywords, -expand, -set/-add/
// -remove editing the file's text in place, and exit code 1 with the error on stderr.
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

TEST(SphDictionaryApp, editsTheTextInPlace)
{
    TempDir dir;
    dir.write("constant/common", "dp 0.5;\n");
    const std::string f = dir.write("constant/properties", caseFile);
    Result r = run(dir, "constant/properties -entry solid/E -set 2e9");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "Set solid/E in constant/properties"));
    r = run(dir, "constant/properties -entry solid/nu -add 0.25");
    EXPECT_EQ(r.code, 0) << r.err;
    r = run(dir, "constant/properties -entry solid/h -remove");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const std::string edited = "FoamFile\n{\n    object properties;\n}\n#include \"common\"\nsolid\n{\n    E 2e9;\n"
                               "    nu 0.25;\n}\n";
    EXPECT_EQ(readText(f), edited);
    r = run(dir, "constant/properties -entry solid/nu -add 0.3");
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(contains(r.err, "Entry exists"));
    // an edit that would not read back as asked leaves the file alone
    r = run(dir, "constant/properties -entry solid/E -set '1 // one'");
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(contains(r.err, "Edit check failed")) << r.err;
    EXPECT_EQ(readText(f), edited);
}

TEST(SphDictionaryApp, includedEntriesAreOverriddenOrRefused)
{
    TempDir dir;
    dir.write("constant/common", "dp 0.5;\n");
    const std::string f = dir.write("constant/properties", caseFile);
    Result r = run(dir, "constant/properties -entry dp -set 0.7");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "note: 'dp' is defined at constant/common:1; appended an overriding entry to "
                     "constant/properties at line 11\n");
    EXPECT_EQ(readText(f), std::string(caseFile) + "dp 0.7;\n");
    EXPECT_EQ(readText(dir.path() + "/constant/common"), "dp 0.5;\n");
    dir.write("constant/properties", caseFile);
    r = run(dir, "constant/properties -entry dp -remove");
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(contains(r.err, "cannot remove 'dp' from constant/properties: it is defined at constant/common:1"))
        << r.err;
    EXPECT_EQ(readText(f), caseFile);
}

TEST(SphDictionaryApp, setOnTheDamBreakBlockParticlesDictChangesOneLine)
{
    TempDir dir;
    const std::string original = readText(SPH_SOURCE_DIR "/tutorials/damBreak3D/system/blockParticlesDict");
    const std::string f = dir.write("system/blockParticlesDict", original);
    const std::string before = run(dir, "system/blockParticlesDict -entry domain/max -value").out;
    Result r = run(dir, "system/blockParticlesDict -entry dp -set 0.0014");
    EXPECT_EQ(r.code, 0) << r.err;
    std::string expected = original;
    const std::size_t at = expected.find("dp      0.0029;");
    ASSERT_NE(at, std::string::npos);
    EXPECT_EQ(readText(f), expected.replace(at, 15, "dp      0.0014;"));
    r = run(dir, "system/blockParticlesDict -expand");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "dp              0.0014;"));
    EXPECT_EQ(run(dir, "system/blockParticlesDict -keywords").out, "dp\ndomain\nfluid\nwalls\n");  // #remove works
    EXPECT_EQ(run(dir, "system/blockParticlesDict -entry domain/max -value").out, before);  // #eval works
}

// the rubber gate's width W, a geometry parameter that the file drops again
// with #remove: -entry prints it (with a note), -set edits it where it is
// defined and the entries above the #remove follow
TEST(SphDictionaryApp, aVariableDroppedByRemoveIsPrintedAndSet)
{
    TempDir dir;
    dir.write("system/blockParticlesDict", readText(SPH_SOURCE_DIR "/tutorials/rubberGate/system/blockParticlesDict"));
    Result r = run(dir, "system/blockParticlesDict -entry W -value");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out, "0.05\n");
    EXPECT_TRUE(contains(r.err, "'W' is dropped again by a #remove")) << r.err;
    r = run(dir, "system/blockParticlesDict -entry W -set 0.01");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "entries using 'W' changed with it: domain/max")) << r.err;
    EXPECT_EQ(run(dir, "system/blockParticlesDict -entry W -value").out, "0.01\n");
    EXPECT_EQ(run(dir, "system/blockParticlesDict -entry fluid/column/max -value").out, "(0.1 0.01 0.14)\n");
    EXPECT_EQ(run(dir, "system/blockParticlesDict -keywords").out.find("W\n"), std::string::npos);  // still dropped
    // a keyword that is neither an entry nor a dropped variable is still an error
    EXPECT_EQ(run(dir, "system/blockParticlesDict -entry Width -value").code, 1);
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
