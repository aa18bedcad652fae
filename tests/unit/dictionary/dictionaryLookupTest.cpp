// Typed getters, dimensions, defaults and the errors of look-up: each names
// the keyword, the dictionary, the file and the lines of the entry.
#include "dictionaryTestSupport.H"
#include <gtest/gtest.h>

using namespace sph;
using namespace sph::test;

namespace
{
const Dimension dimKinematicViscosity{0, 2, -1, 0, 0, 0, 0};

const char* text = R"(nu1 [0 2 -1 0 0 0 0] 1e-6;
nu2 nu [0 2 -1 0 0 0 0] 2e-6;
nu3 3e-6;
g [0 1 -2 0 0 0 0] (0 0 -9.81);
short [0 2 -1 0 0] 4e-6;
word  linear;
frac  2.5;
neg   -1;
list  (1 2);
sub { x 1; }
multi
(
    1 2
);
)";
}

TEST(DictionaryLookup, dimensionedValuesInBothForms)
{
    const Dictionary d = Dictionary::parseString(text, "transport");
    EXPECT_EQ(d.getScalar("nu1", &dimKinematicViscosity), 1e-6);
    EXPECT_EQ(d.getScalar("nu2", &dimKinematicViscosity), 2e-6);
    EXPECT_EQ(d.getScalar("nu3", &dimKinematicViscosity), 3e-6);  // plain numbers carry no dimensions
    EXPECT_EQ(d.getScalar("short", &dimKinematicViscosity), 4e-6);
    EXPECT_EQ(d.getScalar("nu1"), 1e-6);
    EXPECT_EQ(d.getVector("g", &dimAcceleration), (std::array<double, 3>{0, 0, -9.81}));
    const FatalError e = errorOf([&] { d.getScalar("nu2", &dimPressure); });
    EXPECT_EQ(e.title(), "Bad entry");
    EXPECT_EQ(e.message(), "keyword 'nu2' in top-level dictionary of transport: dimensions [0 2 -1 0 0 0 0] "
                           "do not match the expected [1 -1 -2 0 0 0 0]");
    EXPECT_EQ(e.where().str(), "transport:2");
    EXPECT_EQ(errorOf([&] { d.getVector("g", &dimVelocity); }).where().str(), "transport:4");
}

TEST(DictionaryLookup, defaultsOnlyWhenAbsent)
{
    const Dictionary d = Dictionary::parseString(text, "transport");
    EXPECT_EQ(d.getScalarOr("none", 7.5), 7.5);
    EXPECT_EQ(d.getScalarOr("nu3", 7.5), 3e-6);
    EXPECT_EQ(d.getIntOr("none", 4), 4);
    EXPECT_EQ(d.getWordOr("none", "x"), "x");
    EXPECT_EQ(d.getWordOr("word", "x"), "linear");
    EXPECT_EQ(d.getChoiceOr("none", {"a", "b"}, "b"), "b");
    EXPECT_EQ(d.getVectorOr("none", {1, 2, 3}), (std::array<double, 3>{1, 2, 3}));
    // present but wrong is still an error
    EXPECT_EQ(errorOf([&] { d.getScalarOr("word", 1.0); }).where().str(), "transport:6");
}

TEST(DictionaryLookup, wrongTypesNameKeywordFileLineAndExpectation)
{
    const Dictionary d = Dictionary::parseString(text, "transport");
    struct Case { std::function<void()> get; const char* message; const char* where; };
    const Case cases[] = {
        {[&] { d.getScalar("word"); }, "keyword 'word' in top-level dictionary of transport: expected a number", "transport:6"},
        {[&] { d.getInt("frac"); }, "expected an integer, got '2.5'", "transport:7"},
        {[&] { d.getPositive("neg"); }, "expected a number > 0, got '-1'", "transport:8"},
        {[&] { d.getBool("word"); }, "expected a switch yes/no/on/off/true/false, got 'linear'", "transport:6"},
        {[&] { d.getWord("list"); }, "expected a single word or \"string\", got '(1 2)'", "transport:9"},
        {[&] { d.getVector("list"); }, "expected a vector (x y z) of three numbers, got '(1 2)'", "transport:9"},
        {[&] { d.getVector("multi"); }, "got '(1 2)'", "transport:11-14"},
        {[&] { d.getScalar("sub"); }, "expected a number, got a sub-dictionary", "transport:10"},
        {[&] { d.subDict("word"); }, "expected a sub-dictionary { ... }, got 'linear'", "transport:6"},
        {[&] { d.getScalarList("word"); }, "expected a list (a b c), N(a b c) or N{a} of numbers", "transport:6"},
        {[&] { d.getWordList("list"); }, "element 0 is '1'", "transport:9"},
        {[&] { d.getVectorList("list"); }, "element 0 is '1'", "transport:9"},
        {[&] { d.subDict("sub").getScalar("y"); }, "keyword 'y' is missing in dictionary 'sub' of transport", "transport:10"},
    };
    for (const auto& c : cases)
    {
        const FatalError e = errorOf(c.get);
        EXPECT_TRUE(contains(e.message(), c.message)) << e.what();
        EXPECT_EQ(e.where().str(), c.where) << e.what();
    }
}

TEST(DictionaryLookup, listSizeMustMatch)
{
    const Dictionary d = Dictionary::parseString("a 3(1 2);\nb -1{2};\nc 2.5{1};");
    EXPECT_TRUE(contains(errorOf([&] { d.getScalarList("a"); }).message(), "a list of 3 elements as its size says (it has 2)"));
    EXPECT_EQ(errorOf([&] { d.getScalarList("b"); }).where().str(), "<string>:2");
    EXPECT_EQ(errorOf([&] { d.getScalarList("c"); }).where().str(), "<string>:3");
}

TEST(DictionaryLookup, missingKeywordSuggestsANearOne)
{
    const Dictionary d = Dictionary::parseString("solids\n{\n    plate\n    {\n        youngsModulus 1e9;\n    }\n}\n", "s.dict");
    const FatalError e = errorOf([&] { d.subDict("solids").subDict("plate").getScalar("youngModulus"); });
    EXPECT_EQ(e.title(), "Missing keyword");
    EXPECT_EQ(e.message(), "keyword 'youngModulus' is missing in dictionary 'solids/plate' of s.dict; "
                           "did you mean 'youngsModulus'?");
    EXPECT_EQ(e.where().str(), "s.dict:3-6");
}

TEST(DictionaryLookup, checkKeywordsSuggestsAndListsValidOnes)
{
    const Dictionary d = Dictionary::parseString("FoamFile { object c; }\nendTime 1;\n\nendTme 2;\n", "controlDict");
    EXPECT_NO_THROW(d.checkKeywords({"endTime", "endTme"}));
    const FatalError e = errorOf([&] { d.checkKeywords({"writeInterval", "endTime", "deltaT"}); });
    EXPECT_EQ(e.title(), "Unknown keyword");
    EXPECT_EQ(e.message(), "Unknown keyword 'endTme' in top-level dictionary of controlDict; did you mean 'endTime'?"
                           "\n    Valid keywords: deltaT endTime writeInterval");
    EXPECT_EQ(e.where().str(), "controlDict:4");
    const Dictionary s = Dictionary::parseString("a\n{\n    zzz 1;\n}\n", "f");
    const FatalError far = errorOf([&] { s.subDict("a").checkKeywords({"type"}); });
    EXPECT_EQ(far.message(), "Unknown keyword 'zzz' in dictionary 'a' of f\n    Valid keywords: type");
    EXPECT_EQ(far.where().str(), "f:3");
}

TEST(DictionaryLookup, getChoiceListsSortedValidWords)
{
    const Dictionary d = Dictionary::parseString("\nkernel wendland;\n", "k");
    EXPECT_EQ(d.getChoice("kernel", {"wendlandC2", "wendland", "cubic"}), "wendland");
    const FatalError e = errorOf([&] { d.getChoice("kernel", {"wendlandC2", "cubic", "quintic"}); });
    EXPECT_EQ(e.message(), "keyword 'kernel' in top-level dictionary of k: 'wendland' is not valid; valid choices: "
                           "cubic quintic wendlandC2; did you mean 'wendlandC2'?");
    EXPECT_EQ(e.where().str(), "k:2");
}

TEST(DictionaryLookup, failIsLocatedAtTheEntryOrTheDictionary)
{
    const Dictionary d = Dictionary::parseString("a 1;\nb\n{\n}\n", "f");
    EXPECT_EQ(errorOf([&] { d.fail("b", "too small"); }).message(), "keyword 'b' in top-level dictionary of f: too small");
    EXPECT_EQ(errorOf([&] { d.fail("b", "x"); }).where().str(), "f:2-4");
    EXPECT_EQ(errorOf([&] { d.fail("zz", "x"); }).where().str(), "f:1-5");
}
