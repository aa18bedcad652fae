// Typed getters of Dictionary: each error names the keyword, the dictionary,
// the file and lines of the entry, and what was expected.
#include "dictionary.H"
#include "dictionaryValue.H"
#include <algorithm>
#include <cmath>

namespace sph
{
namespace
{
std::string got(const Entry& e) { return "got '" + Dictionary::valueText(e) + "'"; }

const std::vector<Token>& valueTokens(const Dictionary& d, const std::string& key, const char* expected)
{
    const Entry& e = d.entry(key);
    if (e.isDict()) d.fail(key, std::string("expected ") + expected + ", got a sub-dictionary { ... }");
    return e.tokens;
}

void checkDimension(const Dictionary& d, const std::string& key, bool has, const Dimension& dim,
                    const Dimension* expected)
{
    if (expected && has && dim != *expected)
        d.fail(key, "dimensions " + dimensionText(dim) + " do not match the expected " + dimensionText(*expected));
}

long integerOf(const Dictionary& d, const std::string& key, const Token& t)
{
    if (t.kind != Token::Kind::number || t.number != std::floor(t.number) || std::fabs(t.number) > 9.0e15)
        d.fail(key, "expected an integer, got '" + t.text + "'");
    return static_cast<long>(t.number);
}

const char* boolWords[] = {"yes", "no", "on", "off", "true", "false"};
}

double Dictionary::getScalar(const std::string& key, const Dimension* dim) const
{
    const auto& tokens = valueTokens(*this, key, "a number");
    DimensionedScalar v;
    const std::string why = readScalar(tokens, v);
    if (!why.empty()) fail(key, "expected " + why + ", " + got(entry(key)));
    checkDimension(*this, key, v.hasDimension, v.dimension, dim);
    return v.value;
}

double Dictionary::getScalarOr(const std::string& key, double deflt, const Dimension* dim) const
{
    return found(key) ? getScalar(key, dim) : deflt;
}

double Dictionary::getPositive(const std::string& key, const Dimension* dim) const
{
    const double v = getScalar(key, dim);
    if (!(v > 0)) fail(key, "expected a number > 0, " + got(entry(key)));
    return v;
}

long Dictionary::getInt(const std::string& key) const
{
    const auto& tokens = valueTokens(*this, key, "an integer");
    if (tokens.size() != 1) fail(key, "expected an integer, " + got(entry(key)));
    return integerOf(*this, key, tokens[0]);
}

long Dictionary::getIntOr(const std::string& key, long deflt) const
{
    return found(key) ? getInt(key) : deflt;
}

bool Dictionary::getBool(const std::string& key) const
{
    const auto& tokens = valueTokens(*this, key, "yes/no/on/off/true/false");
    if (tokens.size() == 1 && tokens[0].kind == Token::Kind::word)
    {
        for (int k = 0; k < 6; ++k)
            if (tokens[0].text == boolWords[k]) return k % 2 == 0;
    }
    fail(key, "expected a switch yes/no/on/off/true/false, " + got(entry(key)));
}

bool Dictionary::getBoolOr(const std::string& key, bool deflt) const
{
    return found(key) ? getBool(key) : deflt;
}

std::string Dictionary::getWord(const std::string& key) const
{
    const auto& tokens = valueTokens(*this, key, "a word");
    if (tokens.size() != 1 ||
        (tokens[0].kind != Token::Kind::word && tokens[0].kind != Token::Kind::string))
        fail(key, "expected a single word or \"string\", " + got(entry(key)));
    return tokens[0].text;
}

std::string Dictionary::getWordOr(const std::string& key, const std::string& deflt) const
{
    return found(key) ? getWord(key) : deflt;
}

std::string Dictionary::getChoice(const std::string& key, const std::vector<std::string>& valid) const
{
    const std::string w = getWord(key);
    if (std::find(valid.begin(), valid.end(), w) != valid.end()) return w;
    std::vector<std::string> sorted = valid;
    std::sort(sorted.begin(), sorted.end());
    std::string list;
    for (const auto& v : sorted) list += (list.empty() ? "" : " ") + v;
    const std::string near = nearestWord(w, valid);
    fail(key, "'" + w + "' is not valid; valid choices: " + list +
                  (near.empty() ? "" : "; did you mean '" + near + "'?"));
}

std::string Dictionary::getChoiceOr(const std::string& key, const std::vector<std::string>& valid,
                                    const std::string& deflt) const
{
    return found(key) ? getChoice(key, valid) : deflt;
}

std::array<double, 3> Dictionary::getVector(const std::string& key, const Dimension* dim) const
{
    const auto& tokens = valueTokens(*this, key, "a vector (x y z)");
    DimensionedVector v;
    const std::string why = readVector(tokens, v);
    if (!why.empty()) fail(key, "expected " + why + ", " + got(entry(key)));
    checkDimension(*this, key, v.hasDimension, v.dimension, dim);
    return v.value;
}

std::array<double, 3> Dictionary::getVectorOr(const std::string& key, const std::array<double, 3>& deflt,
                                              const Dimension* dim) const
{
    return found(key) ? getVector(key, dim) : deflt;
}

std::vector<double> Dictionary::getScalarList(const std::string& key) const
{
    std::vector<std::vector<Token>> items;
    const std::string why = readListItems(valueTokens(*this, key, "a list of numbers"), items);
    if (!why.empty()) fail(key, "expected " + why + " of numbers, " + got(entry(key)));
    std::vector<double> out;
    out.reserve(items.size());
    for (std::size_t k = 0; k < items.size(); ++k)
    {
        if (items[k].size() != 1 || items[k][0].kind != Token::Kind::number)
            fail(key, "expected a list of numbers; element " + std::to_string(k) + " is '" + tokensText(items[k]) + "'");
        out.push_back(items[k][0].number);
    }
    return out;
}

std::vector<std::string> Dictionary::getWordList(const std::string& key) const
{
    std::vector<std::vector<Token>> items;
    const std::string why = readListItems(valueTokens(*this, key, "a list of words"), items);
    if (!why.empty()) fail(key, "expected " + why + " of words, " + got(entry(key)));
    std::vector<std::string> out;
    out.reserve(items.size());
    for (std::size_t k = 0; k < items.size(); ++k)
    {
        const auto& item = items[k];
        if (item.size() != 1 || (item[0].kind != Token::Kind::word && item[0].kind != Token::Kind::string))
            fail(key, "expected a list of words; element " + std::to_string(k) + " is '" + tokensText(item) + "'");
        out.push_back(item[0].text);
    }
    return out;
}

std::vector<std::array<double, 3>> Dictionary::getVectorList(const std::string& key) const
{
    std::vector<std::vector<Token>> items;
    const std::string why = readListItems(valueTokens(*this, key, "a list of vectors"), items);
    if (!why.empty()) fail(key, "expected " + why + " of vectors, " + got(entry(key)));
    std::vector<std::array<double, 3>> out;
    out.reserve(items.size());
    for (std::size_t k = 0; k < items.size(); ++k)
    {
        DimensionedVector v;
        if (!readVector(items[k], v).empty() || v.hasDimension)
            fail(key, "expected a list of vectors (x y z); element " + std::to_string(k) + " is '" +
                          tokensText(items[k]) + "'");
        out.push_back(v.value);
    }
    return out;
}
}
