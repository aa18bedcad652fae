// set/add/remove with scoped keys, lookupScoped, and writing files.
#include "dictionaryTestSupport.H"
#include <gtest/gtest.h>

using namespace sph;
using namespace sph::test;

namespace
{
Dictionary sample()
{
    // returned by value: the moved dictionary must keep working parent links
    return Dictionary::parseString("FoamFile { object s; }\ndp 0.01;\nsolids\n{\n    plate\n    {\n        E 1e9;\n"
                                   "        nu 0.3;\n    }\n}\nlast 1;\n",
                                   "s.dict");
}
}

TEST(DictionaryEdit, setReplacesInPlaceOrAddsWithSubDictionaries)
{
    Dictionary d = sample();
    d.set("solids/plate/E", "2e9");
    d.set("solids/plate/rho", "2500");
    d.set("solids/beam/type", "linear");
    d.set("g", "(0 0 -9.81)");
    const Dictionary& plate = d.subDict("solids").subDict("plate");
    EXPECT_EQ(plate.keys(), (std::vector<std::string>{"E", "nu", "rho"}));
    EXPECT_EQ(plate.getScalar("E"), 2e9);
    EXPECT_EQ(d.subDict("solids").subDict("beam").getWord("type"), "linear");
    EXPECT_EQ(d.subDict("solids").subDict("beam").scopeName(), "solids/beam");
    EXPECT_EQ(d.getVector("g"), (std::array<double, 3>{0, 0, -9.81}));
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"dp", "solids", "last", "g"}));
}

TEST(DictionaryEdit, setParsesBlocksAndVariablesFromTheTargetScope)
{
    Dictionary d = sample();
    d.set("solids/plate/h", "#eval{ 2 * $dp }");
    d.set("solids/plate/Ecopy", "$E");
    d.set("solids/frame", "{ type rigid; pts 2((0 0 0) (1 1 1)); }");
    d.set("FoamFile/object", "renamed");
    const Dictionary& plate = d.subDict("solids").subDict("plate");
    EXPECT_EQ(plate.getScalar("h"), 0.02);
    EXPECT_EQ(plate.getScalar("Ecopy"), 1e9);
    EXPECT_EQ(d.subDict("solids").subDict("frame").getVectorList("pts").size(), 2u);
    EXPECT_EQ(d.subDict("solids").subDict("frame").scopeName(), "solids/frame");
    EXPECT_EQ(d.header()->getWord("object"), "renamed");
    const Dictionary again = Dictionary::parseString(d.toString());
    EXPECT_EQ(again.toString(), d.toString());
}

TEST(DictionaryEdit, addRemoveAndTheirErrors)
{
    Dictionary d = sample();
    d.add("solids/plate/rho", "2500");
    EXPECT_EQ(d.lookupScoped("solids/plate/rho")->tokens[0].number, 2500);
    FatalError e = errorOf([&] { d.add("solids/plate/E", "1"); });
    EXPECT_EQ(e.title(), "Entry exists");
    EXPECT_EQ(e.where().str(), "s.dict:7");
    d.remove("solids/plate/nu");
    EXPECT_EQ(d.lookupScoped("solids/plate/nu"), nullptr);
    e = errorOf([&] { d.remove("solids/plate/nu"); });
    EXPECT_EQ(e.title(), "Missing keyword");
    EXPECT_TRUE(contains(e.message(), "cannot remove 'solids/plate/nu'"));
    e = errorOf([&] { d.set("dp/x", "1"); });
    EXPECT_TRUE(contains(e.message(), "'dp' in top-level dictionary of s.dict is not a dictionary")) << e.what();
    EXPECT_EQ(e.where().str(), "s.dict:2");
    EXPECT_EQ(errorOf([&] { d.set("a//b", "1"); }).title(), "Bad keyword");
    EXPECT_EQ(errorOf([&] { d.set("x", "1; y 2"); }).title(), "Bad value");
    EXPECT_EQ(errorOf([&] { d.set("x", "(1 2"); }).title(), "Syntax error");
    EXPECT_EQ(errorOf([&] { d.set("x", "$nothere"); }).title(), "Undefined variable");
}

TEST(DictionaryEdit, lookupScoped)
{
    const Dictionary d = sample();
    ASSERT_NE(d.lookupScoped("solids/plate/E"), nullptr);
    EXPECT_EQ(d.lookupScoped("solids/plate/E")->where.str(), "s.dict:7");
    EXPECT_TRUE(d.lookupScoped("solids")->isDict());
    EXPECT_EQ(d.lookupScoped("FoamFile/object")->tokens[0].text, "s");
    EXPECT_EQ(d.lookupScoped("solids/none/E"), nullptr);
    EXPECT_EQ(d.lookupScoped("dp/x"), nullptr);
}

TEST(DictionaryEdit, writeFileReplacesTheFileWhole)
{
    TempDir dir;
    const std::string f = dir.write("d", "FoamFile { object d; }\na 1; // comment\n");
    Dictionary d = Dictionary::readFile(f);
    d.set("a", "2");
    d.writeFile(f);
    EXPECT_EQ(readText(f), "FoamFile\n{\n    object          d;\n}\n"
                           "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n"
                           "a               2;\n");
    EXPECT_EQ(errorOf([&] { d.writeFile(dir.path() + "/no/such/dir/f"); }).title(), "Cannot write file");
}
