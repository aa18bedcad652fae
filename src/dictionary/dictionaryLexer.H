// Splits OpenFOAM dictionary text into tokens with their lines and byte ranges.
// Comments are dropped; "#eval{ ... }" becomes one token holding the raw
// expression text. Errors (unterminated comment, string, ${ or #eval{) throw
// FatalError with file:line.
#pragma once
#include "dictionary.H"
#include <string>
#include <vector>

namespace sph
{
struct LexToken
{
    enum class Kind { word, string, number, punctuation, eval, end };
    Kind kind = Kind::end;
    std::string text;   // words/numbers as written, strings unescaped, eval: expression
    double number = 0;
    int line = 0;       // first line
    int lastLine = 0;   // last line (differs for multi-line strings and #eval{ })
    std::size_t offset = 0, endOffset = 0;  // byte range of the token in the text

    bool is(char c) const { return kind == Kind::punctuation && text.size() == 1 && text[0] == c; }
    Token token() const;
};

// The whole text as tokens, ending with one Kind::end token.
std::vector<LexToken> tokenize(const std::string& text, const std::string& file);

// True if text reads back as exactly one word token (so it may be written unquoted).
bool isPlainWord(const std::string& text);
}
