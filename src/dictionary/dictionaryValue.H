// Reading typed values out of an entry's tokens. Each reader returns "" on
// success, else a short description of what was expected; the Dictionary
// getters turn that into a FatalError located at the entry.
#pragma once
#include "dictionary.H"
#include <array>
#include <string>
#include <vector>

namespace sph
{
struct DimensionedScalar
{
    double value = 0;
    bool hasDimension = false;
    Dimension dimension = dimless;
};

struct DimensionedVector
{
    std::array<double, 3> value{0, 0, 0};
    bool hasDimension = false;
    Dimension dimension = dimless;
};

// "2.5", "[0 1 -1 0 0 0 0] 2.5" or "name [0 1 -1 0 0 0 0] 2.5"
std::string readScalar(const std::vector<Token>& tokens, DimensionedScalar& out);
// "(1 2 3)" with the same optional name and dimensions
std::string readVector(const std::vector<Token>& tokens, DimensionedVector& out);
// Elements of "(a b c)", "N(a b c)" or "N{a}"; an element is one token or a
// bracketed group such as "(1 2 3)".
std::string readListItems(const std::vector<Token>& tokens, std::vector<std::vector<Token>>& items);

// "[0 1 -1 0 0 0 0]"
std::string dimensionText(const Dimension& d);
// A keyword as written: plain, or quoted if it would not read back as one word
std::string keywordText(const std::string& keyword);
// Tokens as OpenFOAM text: "(0 0 -9.81)", "3(1 2 3)", "\"a string\""
std::string tokensText(const std::vector<Token>& tokens);
}
