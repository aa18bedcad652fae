#include "dictionaryValue.H"
#include <algorithm>
#include <cmath>

namespace sph
{
namespace
{
constexpr double maxListSize = 1e8;

bool isPunct(const Token& t, char c)
{
    return t.kind == Token::Kind::punctuation && t.text.size() == 1 && t.text[0] == c;
}

// [M L T Θ N I J] with 5 or 7 integer exponents; i at '[' on entry, after ']' on exit
bool readDimension(const std::vector<Token>& t, std::size_t& i, Dimension& dim)
{
    if (i >= t.size() || !isPunct(t[i], '[')) return false;
    dim = dimless;
    std::size_t n = 0;
    for (++i; i < t.size() && !isPunct(t[i], ']'); ++i, ++n)
    {
        if (n >= 7 || t[i].kind != Token::Kind::number || t[i].number != std::floor(t[i].number) ||
            std::fabs(t[i].number) > 1000)
            return false;
        dim[n] = static_cast<int>(t[i].number);
    }
    if (i >= t.size() || (n != 5 && n != 7)) return false;
    ++i;
    return true;
}

// optional "name" and "[dims]" in front of the value; returns the index of the value
std::string readDimensionPrefix(const std::vector<Token>& t, std::size_t& i, bool& has, Dimension& dim)
{
    i = 0;
    has = false;
    if (t.size() > 1 && t[0].kind == Token::Kind::word && isPunct(t[1], '[')) i = 1;
    if (i < t.size() && isPunct(t[i], '['))
    {
        if (!readDimension(t, i, dim)) return "dimensions as 5 or 7 integer exponents [M L T Θ N I J]";
        has = true;
    }
    return "";
}

std::size_t groupEnd(const std::vector<Token>& t, std::size_t i)
{
    int depth = 0;
    for (; i < t.size(); ++i)
    {
        if (t[i].kind != Token::Kind::punctuation) { if (depth == 0) return i + 1; continue; }
        const char c = t[i].text[0];
        if (c == '(' || c == '[' || c == '{') ++depth;
        else if (c == ')' || c == ']' || c == '}') --depth;
        if (depth <= 0) return i + 1;
    }
    return t.size();
}
}

std::string readScalar(const std::vector<Token>& t, DimensionedScalar& out)
{
    const char* expected = "a number, or a dimensioned number like [0 2 -1 0 0 0 0] 1e-6";
    std::size_t i = 0;
    if (!readDimensionPrefix(t, i, out.hasDimension, out.dimension).empty()) return expected;
    if (i + 1 != t.size() || t[i].kind != Token::Kind::number) return expected;
    out.value = t[i].number;
    return "";
}

std::string readVector(const std::vector<Token>& t, DimensionedVector& out)
{
    const char* expected = "a vector (x y z) of three numbers";
    std::size_t i = 0;
    if (!readDimensionPrefix(t, i, out.hasDimension, out.dimension).empty()) return expected;
    if (t.size() != i + 5 || !isPunct(t[i], '(') || !isPunct(t[i + 4], ')')) return expected;
    for (int k = 0; k < 3; ++k)
    {
        if (t[i + 1 + k].kind != Token::Kind::number) return expected;
        out.value[k] = t[i + 1 + k].number;
    }
    return "";
}

std::string readListItems(const std::vector<Token>& t, std::vector<std::vector<Token>>& items)
{
    const char* expected = "a list (a b c), N(a b c) or N{a}";
    items.clear();
    std::size_t i = 0;
    double n = -1;
    if (!t.empty() && t[0].kind == Token::Kind::number)
    {
        n = t[0].number;
        if (n < 0 || n != std::floor(n)) return expected;
        if (n > maxListSize) return "a list of at most 1e8 elements";
        i = 1;
    }
    if (i >= t.size()) return expected;
    if (n >= 0 && isPunct(t[i], '{'))
    {
        const std::size_t end = groupEnd(t, i + 1);
        if (end + 1 != t.size() || !isPunct(t[end], '}') || end == i + 1) return expected;
        const std::vector<Token> item(t.begin() + i + 1, t.begin() + end);
        items.assign(static_cast<std::size_t>(n), item);
        return "";
    }
    if (!isPunct(t[i], '(') || groupEnd(t, i) != t.size()) return expected;
    for (std::size_t k = i + 1; k + 1 < t.size();)
    {
        const std::size_t end = groupEnd(t, k);
        items.emplace_back(t.begin() + k, t.begin() + end);
        k = end;
    }
    if (n >= 0 && static_cast<double>(items.size()) != n)
        return "a list of " + std::to_string(static_cast<long long>(n)) + " elements as its size says (it has " +
               std::to_string(items.size()) + ")";
    return "";
}

std::string dimensionText(const Dimension& d)
{
    std::string s = "[";
    for (std::size_t k = 0; k < d.size(); ++k) s += (k ? " " : "") + std::to_string(d[k]);
    return s + "]";
}

std::string tokensText(const std::vector<Token>& tokens)
{
    std::string s;
    for (std::size_t k = 0; k < tokens.size(); ++k)
    {
        const Token& t = tokens[k];
        if (k > 0)
        {
            const Token& p = tokens[k - 1];
            const bool afterOpen = isPunct(p, '(') || isPunct(p, '[') || isPunct(p, '{');
            // a word with an open '(' directly followed by ')' would read back as one word
            const bool openWord = p.kind == Token::Kind::word &&
                                  std::count(p.text.begin(), p.text.end(), '(') >
                                      std::count(p.text.begin(), p.text.end(), ')');
            const bool beforeClose = isPunct(t, ']') || isPunct(t, '}') || isPunct(t, ';') ||
                                     (isPunct(t, ')') && !openWord);
            const bool sizePrefix = p.kind == Token::Kind::number &&
                                    p.text.find_first_not_of("0123456789") == std::string::npos &&
                                    (isPunct(t, '(') || isPunct(t, '{'));
            if (!afterOpen && !beforeClose && !sizePrefix) s += ' ';
        }
        if (t.kind == Token::Kind::string)
        {
            s += '"';
            for (char c : t.text)
            {
                if (c == '"' || c == '\\') s += '\\';
                s += c;
            }
            s += '"';
        }
        else s += t.text;
    }
    return s;
}
}
