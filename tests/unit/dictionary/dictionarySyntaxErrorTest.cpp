// Every syntax error gives title, what was expected, and file:line; no input
// recurses or grows without bound.
#include "dictionaryTestSupport.H"
#include <gtest/gtest.h>

using namespace sph;
using namespace sph::test;

namespace
{
struct Case
{
    const char* text;
    const char* message;
    const char* where;
};

void expectErrors(const std::vector<Case>& cases)
{
    for (const auto& c : cases)
    {
        const FatalError e = parseError(c.text);
        EXPECT_TRUE(contains(e.message(), c.message)) << c.text << "\n" << e.what();
        EXPECT_EQ(e.where().str(), c.where) << c.text << "\n" << e.what();
    }
}
}

TEST(DictionarySyntax, punctuationErrors)
{
    expectErrors({
        {"a 1;\ns\n{\n    b 2\n}\n", "missing ';' after the value of keyword 'b' (found '}')", "test.dict:4-5"},
        {"a 1;\nb 2\n", "missing ';' after the value of keyword 'b' (reached the end of the file)", "test.dict:2-3"},
        {"a 1;\n}\n", "unmatched '}'", "test.dict:2"},
        {"a 1;\ns\n{\n  b 2;\n", "missing '}' closing dictionary 's' of test.dict opened at line 3", "test.dict:3-5"},
        {"a (1 2));\n", "unbalanced ')' in the value of keyword 'a'", "test.dict:1"},
        {"a\n(\n  1 2\n];\n", "mismatched ']' in the value of keyword 'a': expected ')' to close the '(' of line 2",
         "test.dict:1-4"},
        {"a (1 2;\n", "'(' opened at line 1 is never closed", "test.dict:1-2"},
        {"a 1;\n(1 2);\n", "expected a keyword, got '('", "test.dict:2"},
        {"1 2;\n", "expected a keyword, got '1'", "test.dict:1"},
    });
}

TEST(DictionarySyntax, unterminatedCommentsAndStrings)
{
    expectErrors({
        {"a 1;\n/* open\n\ncomment", "unterminated /* comment (opened at line 2)", "test.dict:2-4"},
        {"a 1;\nb \"open\nstring;\n", "unterminated string (opened with '\"' at line 2)", "test.dict:2-4"},
        {"a ${b;\n", "unterminated '${'", "test.dict:1"},
        {"a 1;\nb #eval{ 1 + \n 2;\n", "unterminated #eval{ (opened at line 2", "test.dict:2-4"},
    });
}

TEST(DictionarySyntax, directiveAndVariableErrors)
{
    expectErrors({
        {"a 1;\n#includ \"x\"\n", "unknown directive '#includ'", "test.dict:2"},
        {"a #calc \"1\";\n", "unknown directive '#calc' in the value of keyword 'a'", "test.dict:1"},
        {"#include\n", "#include expects a file name", "test.dict:1"},
        {"#remove ;\n", "#remove expects a keyword", "test.dict:1"},
        {"#remove (a 1)\n", "#remove ( ... ) expects keywords", "test.dict:1"},
        {"a 1;\n#eval{ 1 }\n", "only allowed in a value", "test.dict:2"},
        {"dp 1;\ns\n{\n    b $dq;\n}\n", "'$dq' is not defined: no keyword 'dq' in dictionary 's' of test.dict or the "
                                    "dictionaries around it; did you mean 'dp'?", "test.dict:4"},
        {"s { x 1; }\nb $s/y;\n", "'$s/y' is not defined: no keyword 'y' in dictionary 's'", "test.dict:2"},
        {"x 1;\nb $x/y;\n", "'x' is not a dictionary", "test.dict:2"},
        {"b $../x;\n", "goes above the top-level dictionary", "test.dict:1"},
        {"b $;\n", "names no keyword", "test.dict:1"},
        {"s { a 1; }\nb (1 $s);\n", "'$s' is a dictionary", "test.dict:2"},
        {"x 1;\n$x;\n", "splices a sub-dictionary, but 'x' is not a dictionary", "test.dict:2"},
    });
}

TEST(DictionarySyntax, includeErrors)
{
    TempDir dir;
    const std::string self = dir.write("self", "a 1;\n#include \"self\"\n");
    const std::string one = dir.write("one", "a 1;\n\n#include \"two\"\n");
    const std::string two = dir.write("two", "#include \"one\"\n");
    const std::string missing = dir.write("missing", "a 1;\n#include \"sub/none\"\n");
    const std::string folder = dir.write("folder", "#include \".\"\n");

    FatalError e = errorOf([&] { Dictionary::readFile(self); });
    EXPECT_EQ(e.title(), "Recursive include");
    EXPECT_EQ(e.where().str(), self + ":2");
    e = errorOf([&] { Dictionary::readFile(one); });
    EXPECT_EQ(e.title(), "Recursive include");
    EXPECT_EQ(e.where().str(), two + ":1");
    e = errorOf([&] { Dictionary::readFile(missing); });
    EXPECT_EQ(e.title(), "Include not found");
    EXPECT_TRUE(contains(e.message(), "#include \"sub/none\": cannot find a file '" + dir.path() + "/sub/none'")) << e.what();
    EXPECT_EQ(e.where().str(), missing + ":2");
    EXPECT_EQ(errorOf([&] { Dictionary::readFile(folder); }).title(), "Include not found");
    EXPECT_EQ(errorOf([&] { Dictionary::readFile(dir.path() + "/none"); }).title(), "Cannot read file");

    // a chain of distinct files deeper than the limit
    for (int k = 0; k < 20; ++k)
        dir.write("chain" + std::to_string(k), "#include \"chain" + std::to_string(k + 1) + "\"\n");
    dir.write("chain20", "end 1;\n");
    e = errorOf([&] { Dictionary::readFile(dir.path() + "/chain0"); });
    EXPECT_TRUE(contains(e.message(), "includes nested deeper than 16 files")) << e.what();
}

TEST(DictionarySyntax, depthAndExpansionAreBounded)
{
    std::string deep;
    for (int k = 0; k < 10000; ++k) deep += "a{";
    const FatalError e = parseError(deep);
    EXPECT_TRUE(contains(e.message(), "nested deeper than 64 levels")) << e.what();
    EXPECT_EQ(e.where().str(), "test.dict:1");

    std::string doubling = "v0 (1 2);\n";
    for (int k = 1; k < 40; ++k)
        doubling += "v" + std::to_string(k) + " ($v" + std::to_string(k - 1) + " $v" + std::to_string(k - 1) + ");\n";
    const FatalError big = parseError(doubling);
    EXPECT_EQ(big.title(), "Expansion too large");
    EXPECT_GT(big.where().firstLine, 15);

    std::string splices = "d0 { a 1; b 2; }\n";
    for (int k = 1; k < 40; ++k)
        splices += "d" + std::to_string(k) + " { $d" + std::to_string(k - 1) + "; x" + std::to_string(k) + " $d" + std::to_string(k - 1) + "; }\n";
    EXPECT_EQ(parseError(splices).title(), "Expansion too large");
}
