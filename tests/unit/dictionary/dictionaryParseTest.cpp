// Basic syntax: header, entries, sub-dictionaries, lists, comments, source
// locations, duplicate keywords and writing back.
#include "dictionaryTestSupport.H"
#include <gtest/gtest.h>

using namespace sph;
using namespace sph::test;

namespace
{
const char* controlText = R"(/*--------------------------------*- C++ -*----------------------------------*\
  a banner comment
\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      controlDict;
}
// * * * * * * * * * * * * * //

endTime     0.5;   // seconds
nSteps      120;
application sphFsiFoam;
title       "plate \"A\" test";
gravity     (0 0 -9.81);
writeFormat binary; /* a block
comment over
three lines */
solids
{
    plate
    {
        E       7e10;
        points
        (
            (0 0 0)
            (1 0 0)
        );
    }
}
scheme      div(phi,U);
empty;
)";
}

TEST(DictionaryParse, headerIsKeptApartFromEntries)
{
    const Dictionary d = Dictionary::parseString(controlText, "system/controlDict");
    ASSERT_NE(d.header(), nullptr);
    EXPECT_EQ(d.header()->getWord("object"), "controlDict");
    EXPECT_EQ(d.header()->getScalar("version"), 2.0);
    EXPECT_FALSE(d.found("FoamFile"));
    const std::vector<std::string> keys{"endTime", "nSteps",  "application", "title", "gravity",
                                        "writeFormat", "solids", "scheme", "empty"};
    EXPECT_EQ(d.keys(), keys);
}

TEST(DictionaryParse, valuesOfEveryKind)
{
    const Dictionary d = Dictionary::parseString(controlText, "system/controlDict");
    EXPECT_EQ(d.getScalar("endTime"), 0.5);
    EXPECT_EQ(d.getInt("nSteps"), 120);
    EXPECT_EQ(d.getWord("application"), "sphFsiFoam");
    EXPECT_EQ(d.getWord("title"), "plate \"A\" test");
    EXPECT_EQ(d.getVector("gravity"), (std::array<double, 3>{0, 0, -9.81}));
    EXPECT_EQ(d.getWord("scheme"), "div(phi,U)");
    EXPECT_TRUE(d.findEntry("empty")->tokens.empty());
    const Dictionary& plate = d.subDict("solids").subDict("plate");
    EXPECT_EQ(plate.scopeName(), "solids/plate");
    EXPECT_EQ(plate.fileName(), "system/controlDict");
    EXPECT_EQ(plate.getScalar("E"), 7e10);
    const auto points = plate.getVectorList("points");
    ASSERT_EQ(points.size(), 2u);
    EXPECT_EQ(points[1], (std::array<double, 3>{1, 0, 0}));
}

TEST(DictionaryParse, entriesKeepFileAndLineRange)
{
    const Dictionary d = Dictionary::parseString(controlText, "system/controlDict");
    EXPECT_EQ(d.entry("endTime").where.str(), "system/controlDict:13");
    EXPECT_EQ(d.entry("writeFormat").where.str(), "system/controlDict:18");
    EXPECT_EQ(d.entry("solids").where.str(), "system/controlDict:21-32");  // after a 3-line comment
    const Dictionary& plate = d.subDict("solids").subDict("plate");
    EXPECT_EQ(plate.where().str(), "system/controlDict:23-31");
    EXPECT_EQ(plate.entry("points").where.str(), "system/controlDict:26-30");
    EXPECT_EQ(d.where().firstLine, 1);
}

TEST(DictionaryParse, booleansInAllSpellings)
{
    const Dictionary d = Dictionary::parseString("a yes; b no; c on; d off; e true; f false;");
    EXPECT_TRUE(d.getBool("a"));
    EXPECT_FALSE(d.getBool("b"));
    EXPECT_TRUE(d.getBool("c"));
    EXPECT_FALSE(d.getBool("d"));
    EXPECT_TRUE(d.getBool("e"));
    EXPECT_FALSE(d.getBool("f"));
    EXPECT_TRUE(d.getBoolOr("missing", true));
}

TEST(DictionaryParse, listsInAllForms)
{
    const Dictionary d = Dictionary::parseString(
        "a (1 2.5 -3e2); b 3(4 5 6); c 4{0.5}; d (); e 0(); f (x \"y z\" w); g 2{word};"
        "h 2((1 2 3) (4 5 6)); i 3{(1 0 0)};");
    EXPECT_EQ(d.getScalarList("a"), (std::vector<double>{1, 2.5, -300}));
    EXPECT_EQ(d.getScalarList("b"), (std::vector<double>{4, 5, 6}));
    EXPECT_EQ(d.getScalarList("c"), (std::vector<double>{0.5, 0.5, 0.5, 0.5}));
    EXPECT_TRUE(d.getScalarList("d").empty());
    EXPECT_TRUE(d.getScalarList("e").empty());
    EXPECT_EQ(d.getWordList("f"), (std::vector<std::string>{"x", "y z", "w"}));
    EXPECT_EQ(d.getWordList("g"), (std::vector<std::string>{"word", "word"}));
    EXPECT_EQ(d.getVectorList("h")[1], (std::array<double, 3>{4, 5, 6}));
    EXPECT_EQ(d.getVectorList("i").size(), 3u);
    EXPECT_EQ(d.getVectorList("i")[2], (std::array<double, 3>{1, 0, 0}));
}

TEST(DictionaryParse, laterValueReplacesEarlierAndDictionariesMerge)
{
    const Dictionary d = Dictionary::parseString("a 1; s { x 1; y 2; } b 2; a 3; s { y 5; z 6; }");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "s", "b"}));
    EXPECT_EQ(d.getScalar("a"), 3);
    EXPECT_EQ(d.subDict("s").keys(), (std::vector<std::string>{"x", "y", "z"}));
    EXPECT_EQ(d.subDict("s").getScalar("y"), 5);
}

TEST(DictionaryParse, quotedKeywordsAndStringsWithEscapes)
{
    const Dictionary d = Dictionary::parseString(R"x("(a|b)" 1; path "C:\\dir\\f"; q "say \"hi\"";)x");
    EXPECT_EQ(d.getScalar("(a|b)"), 1);
    EXPECT_EQ(d.getWord("path"), "C:\\dir\\f");
    EXPECT_EQ(d.getWord("q"), "say \"hi\"");
}

TEST(DictionaryParse, toStringReparsesToTheSameContent)
{
    const std::string text = std::string(controlText) +
                             R"x("(a|b)" 1; "1" x; q "say \"hi\" \\"; f (g(x) h); l 3(1 2 3); r 2{(0 1 2)};
                                nu nu [0 2 -1 0 0 0 0] 1e-6; lst ( { a 1; } { b (2 3); } );)x";
    const Dictionary d = Dictionary::parseString(text, "a.dict");
    const std::string written = d.toString();
    const Dictionary again = Dictionary::parseString(written, "b.dict");
    EXPECT_EQ(again.toString(), written);
    EXPECT_EQ(again.keys(), d.keys());
    EXPECT_EQ(again.header()->getWord("object"), "controlDict");
    EXPECT_EQ(again.getWord("q"), "say \"hi\" \\");
    EXPECT_EQ(again.getScalar("(a|b)"), 1);
    EXPECT_EQ(again.getWord("1"), "x");
    EXPECT_EQ(again.getScalarList("l"), (std::vector<double>{1, 2, 3}));
    EXPECT_TRUE(contains(written, "gravity         (0 0 -9.81);\n"));
    EXPECT_TRUE(contains(written, "l               3(1 2 3);\n"));
    EXPECT_TRUE(contains(written, "FoamFile\n{\n    version         2.0;\n"));
    EXPECT_EQ(Dictionary::valueText(d.entry("f")), "(g(x) h)");
}

TEST(DictionaryParse, copiesAreDeep)
{
    const Dictionary d = Dictionary::parseString("s { t { x 1; } }");
    Dictionary copy = d;
    copy.set("s/t/x", "2");
    EXPECT_EQ(d.subDict("s").subDict("t").getScalar("x"), 1);
    EXPECT_EQ(copy.subDict("s").subDict("t").getScalar("x"), 2);
    const Dictionary sub = d.subDict("s");
    EXPECT_EQ(sub.subDict("t").scopeName(), "s/t");
}

TEST(NearestWord, suggestsOnlyCloseWords)
{
    const std::vector<std::string> words{"endTime", "deltaT", "writeInterval", "E", "nu"};
    EXPECT_EQ(nearestWord("endTme", words), "endTime");
    EXPECT_EQ(nearestWord("endtime", words), "endTime");
    EXPECT_EQ(nearestWord("detlaT", words), "deltaT");
    EXPECT_EQ(nearestWord("writeIntervall", words), "writeInterval");
    EXPECT_EQ(nearestWord("nuu", words), "nu");
    EXPECT_EQ(nearestWord("solver", words), "");
    EXPECT_EQ(nearestWord("x", words), "");
    EXPECT_EQ(nearestWord("abc", {}), "");
}
