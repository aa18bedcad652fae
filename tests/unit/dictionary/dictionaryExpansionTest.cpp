// #include, $variables, splicing, #remove and #eval.
#include "dictionaryTestSupport.H"
#include <gtest/gtest.h>
#include <cmath>
#include <cstdlib>

using namespace sph;
using namespace sph::test;

TEST(DictionaryInclude, relativeToTheIncludingFile)
{
    TempDir dir;
    dir.write("case/constant/common/material", "FoamFile { object material; }\nrho 1000;\n\nmu 1e-3;\n");
    dir.write("case/constant/physics", "#include \"common/material\"\nnu #eval{ $mu / $rho };\n");
    const std::string top = dir.write("case/system/setup", "c 1;\n#include \"../constant/physics\"\nd $rho;\n");
    const Dictionary d = Dictionary::readFile(top);
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"c", "rho", "mu", "nu", "d"}));
    EXPECT_EQ(d.getScalar("nu"), 1e-3 / 1000);
    EXPECT_EQ(d.getScalar("d"), 1000);
    EXPECT_EQ(d.entry("mu").where.str(), dir.path() + "/case/system/../constant/common/material:4");
    EXPECT_EQ(d.entry("nu").where.firstLine, 2);
    EXPECT_EQ(d.header(), nullptr);  // the included file's header is not the top file's header
}

TEST(DictionaryInclude, ifPresentSkipsMissingFiles)
{
    TempDir dir;
    const std::string f = dir.write("d", "#includeIfPresent \"nothere\"\n#includeIfPresent \"there\"\na 1;\n");
    dir.write("there", "b 2;\n");
    const Dictionary d = Dictionary::readFile(f);
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"b", "a"}));
}

TEST(DictionaryInclude, etcFromArgumentThenEnvironmentThenBuild)
{
    TempDir dir;
    dir.write("etc1/defaults", "x 1;\n");
    dir.write("etc2/defaults", "x 2;\n");
    const std::string text = "#includeEtc \"defaults\"\n";
    EXPECT_EQ(Dictionary::parseString(text, "t", dir.path() + "/etc1").getScalar("x"), 1);
    ::setenv("SPH_ETC_DIR", (dir.path() + "/etc2").c_str(), 1);
    EXPECT_EQ(Dictionary::parseString(text, "t").getScalar("x"), 2);
    EXPECT_EQ(Dictionary::parseString(text, "t", dir.path() + "/etc1").getScalar("x"), 1);
    ::unsetenv("SPH_ETC_DIR");
    const FatalError e = errorOf([&] { Dictionary::parseString(text, "t"); });
    EXPECT_TRUE(contains(e.message(), std::string(SPH_SOURCE_DIR) + "/etc/defaults")) << e.what();
    EXPECT_EQ(e.where().str(), "t:1");
}

TEST(DictionaryVariables, plainBracedScopedParentAndTop)
{
    const Dictionary d = Dictionary::parseString(R"(
dp 0.01;
g (0 0 -9.81);
fluid { rho 1000; inner { c 5; } }
solid
{
    rho 2500;
    a $dp;
    b ${dp};
    c $fluid/rho;
    d $fluid/inner/c;
    e $../g;
    f $:fluid.inner.c;
    h $/fluid/rho;
    i $rho;
    j (1 $dp 3);
    sub { k $rho; l $../rho; m $../../dp; }
}
)");
    const Dictionary& s = d.subDict("solid");
    EXPECT_EQ(s.getScalar("a"), 0.01);
    EXPECT_EQ(s.getScalar("b"), 0.01);
    EXPECT_EQ(s.getScalar("c"), 1000);
    EXPECT_EQ(s.getScalar("d"), 5);
    EXPECT_EQ(s.getVector("e"), (std::array<double, 3>{0, 0, -9.81}));
    EXPECT_EQ(s.getScalar("f"), 5);
    EXPECT_EQ(s.getScalar("h"), 1000);
    EXPECT_EQ(s.getScalar("i"), 2500);  // nearest scope first
    EXPECT_EQ(s.getVector("j"), (std::array<double, 3>{1, 0.01, 3}));
    EXPECT_EQ(s.subDict("sub").getScalar("k"), 2500);
    EXPECT_EQ(s.subDict("sub").getScalar("l"), 2500);
    EXPECT_EQ(s.subDict("sub").getScalar("m"), 0.01);
}

TEST(DictionaryVariables, dictionaryCopyAndSplicing)
{
    const Dictionary d = Dictionary::parseString(R"(
base { type linear; E 1e9; inner { x 1; } }
copy $base;
plate { $base; E 2e9; extra 1; }
)");
    EXPECT_EQ(d.subDict("copy").getWord("type"), "linear");
    EXPECT_EQ(d.subDict("copy").subDict("inner").scopeName(), "copy/inner");
    const Dictionary& p = d.subDict("plate");
    EXPECT_EQ(p.keys(), (std::vector<std::string>{"type", "E", "inner", "extra"}));
    EXPECT_EQ(p.getScalar("E"), 2e9);
    EXPECT_EQ(p.subDict("inner").scopeName(), "plate/inner");
    EXPECT_EQ(d.subDict("base").getScalar("E"), 1e9);
}

TEST(DictionaryVariables, removeOneOrAList)
{
    const Dictionary d = Dictionary::parseString("a 1; b 2; c 3; d 4; #remove b\n#remove (c d nothere)\ne 5;");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "e"}));
}

TEST(DictionaryEval, arithmeticPrecedenceAndFunctions)
{
    const Dictionary d = Dictionary::parseString(R"(
dp 0.01;
s { h 3; }
nu [0 2 -1 0 0 0 0] 2e-6;
dx #eval{ $dp * 2 };
a #eval{ 2 + 3 * 4 ^ 2 / 8 };
b #eval{ -2^2 };
c #eval{ 2^-1 + (1 - 3) * -2 };
d #eval{ sqrt(16) + pow(2, 3) + exp(0) + abs(-1) + sin(0) + cos(0) };
e #eval{ 2 * pi };
f #eval "1 + ${s/h}";
g #eval{ $nu * 1e6 };
h #eval{2^3^2};
i #eval{ floor(2.7) + ceil(-2.7) + 10 * ceil(2.2) + 100 * floor(-0.5) };
list (1 #eval{ 1 + 1 } 3);
)");
    EXPECT_DOUBLE_EQ(d.getScalar("dx"), 0.02);
    EXPECT_EQ(d.getScalar("a"), 8);
    EXPECT_EQ(d.getScalar("b"), -4);
    EXPECT_EQ(d.getScalar("c"), 4.5);
    EXPECT_EQ(d.getScalar("d"), 15);
    EXPECT_EQ(d.getScalar("i"), 2 - 2 + 30 - 100);
    EXPECT_DOUBLE_EQ(d.getScalar("e"), 2 * M_PI);
    EXPECT_EQ(d.getScalar("f"), 4);
    EXPECT_DOUBLE_EQ(d.getScalar("g"), 2);
    EXPECT_EQ(d.getScalar("h"), 512);
    EXPECT_EQ(d.getScalarList("list"), (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(Dictionary::valueText(d.entry("e")), "6.283185307179586");
}

TEST(DictionaryEval, errorsNameTheExpressionAndLine)
{
    struct Case { const char* text; const char* message; int line; };
    const Case cases[] = {
        {"a 1;\nb #eval{ foo(2) };", "unknown function or name 'foo'", 2},
        {"a 1;\n\nb #eval{ (1 + 2 };", "expected ')'", 3},
        {"w word;\nb #eval{ $w * 2 };", "$w is not a number", 2},
        {"b #eval{ 1 / 0 };", "not a finite number", 1},
        {"b #eval{ 1 + };", "unexpected end", 1},
        {"b #eval{ $nothere };", "'${nothere}' is not defined", 1},
        {"b #eval{ 1 2 };", "unexpected '2'", 1},
        {"b #eval 3;", "#eval expects { expression }", 1},
    };
    for (const auto& c : cases)
    {
        const FatalError e = parseError(c.text);
        EXPECT_TRUE(contains(e.message(), c.message)) << c.text << "\n" << e.what();
        EXPECT_EQ(e.where().firstLine, c.line) << c.text;
        EXPECT_EQ(e.where().file, "test.dict");
    }
    const FatalError deep = parseError("a #eval{" + std::string(5000, '(') + "1" + std::string(5000, ')') + "};");
    EXPECT_TRUE(contains(deep.message(), "nested too deeply"));
}
