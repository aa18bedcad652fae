#include "dictionaryLexer.H"
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace sph
{
Token LexToken::token() const
{
    Token t;
    t.kind = kind == Kind::string ? Token::Kind::string
           : kind == Kind::number ? Token::Kind::number
           : kind == Kind::punctuation ? Token::Kind::punctuation
                                       : Token::Kind::word;
    t.text = text;
    t.number = number;
    t.line = line;
    return t;
}

namespace
{
bool isDelimiter(char c)
{
    return c == ';' || c == '(' || c == ')' || c == '{' || c == '}' || c == '[' || c == ']' ||
           c == '"' || c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

// A number as OpenFOAM writes one: digits, sign, point and exponent only, finite.
bool readNumber(const std::string& s, double& value)
{
    if (s.empty() || s.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
    if (s.find_first_of("0123456789") == std::string::npos) return false;
    const char* begin = s.c_str();
    char* end = nullptr;
    errno = 0;
    value = std::strtod(begin, &end);
    return end == begin + s.size() && errno != ERANGE && std::isfinite(value);
}

class Lexer
{
public:
    Lexer(const std::string& text, const std::string& file) : s_(text), file_(file) {}

    std::vector<LexToken> run()
    {
        std::vector<LexToken> out;
        for (;;)
        {
            skipSpaceAndComments();
            LexToken t;
            t.line = line_;
            t.offset = i_;
            if (i_ >= s_.size())
            {
                t.lastLine = line_;
                t.endOffset = i_;
                out.push_back(t);
                return out;
            }
            const char c = s_[i_];
            if (c == '"') readString(t);
            else if (isDelimiter(c))
            {
                t.kind = LexToken::Kind::punctuation;
                t.text = std::string(1, c);
                ++i_;
            }
            else readWord(t);
            t.lastLine = line_;
            if (t.kind == LexToken::Kind::word && t.text == "#eval") readEval(t);
            t.endOffset = i_;
            out.push_back(std::move(t));
        }
    }

private:
    [[noreturn]] void fail(const std::string& title, const std::string& msg, int first) const
    {
        throw FatalError(title, msg, SourceLocation{file_, first, line_});
    }

    bool startsComment() const
    {
        return s_[i_] == '/' && i_ + 1 < s_.size() && (s_[i_ + 1] == '/' || s_[i_ + 1] == '*');
    }

    void skipSpaceAndComments()
    {
        while (i_ < s_.size())
        {
            const char c = s_[i_];
            if (c == '\n') { ++line_; ++i_; }
            else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') ++i_;
            else if (startsComment() && s_[i_ + 1] == '/')
            {
                while (i_ < s_.size() && s_[i_] != '\n') ++i_;
            }
            else if (startsComment())
            {
                const int first = line_;
                i_ += 2;
                for (;;)
                {
                    if (i_ + 1 >= s_.size())
                    {
                        i_ = s_.size();
                        fail("Syntax error", "unterminated /* comment (opened at line " +
                                                 std::to_string(first) + ")", first);
                    }
                    if (s_[i_] == '*' && s_[i_ + 1] == '/') { i_ += 2; break; }
                    if (s_[i_] == '\n') ++line_;
                    ++i_;
                }
            }
            else return;
        }
    }

    void readString(LexToken& t)
    {
        t.kind = LexToken::Kind::string;
        const int first = line_;
        ++i_;
        for (;;)
        {
            if (i_ >= s_.size())
                fail("Syntax error", "unterminated string (opened with '\"' at line " +
                                         std::to_string(first) + ")", first);
            const char c = s_[i_++];
            if (c == '"') return;
            if (c == '\\' && i_ < s_.size() && (s_[i_] == '"' || s_[i_] == '\\'))
            {
                t.text += s_[i_++];
                continue;
            }
            if (c == '\n') ++line_;
            t.text += c;
        }
    }

    // A run of word characters; a number if it reads as one, else a word that
    // may carry balanced parentheses (div(phi,U)). "$" words may be "${...}".
    void readWord(LexToken& t)
    {
        t.kind = LexToken::Kind::word;
        if (s_[i_] == '$' && i_ + 1 < s_.size() && s_[i_ + 1] == '{')
        {
            const std::size_t close = s_.find('}', i_);
            const std::size_t newline = s_.find('\n', i_);
            if (close == std::string::npos || close > newline)
                fail("Syntax error", "unterminated '${' (expected '}' on the same line)", line_);
            t.text = s_.substr(i_, close + 1 - i_);
            i_ = close + 1;
            return;
        }
        const std::size_t start = i_;
        while (i_ < s_.size() && !isDelimiter(s_[i_]) && !startsComment()) ++i_;
        t.text = s_.substr(start, i_ - start);
        if (readNumber(t.text, t.number))
        {
            t.kind = LexToken::Kind::number;
            return;
        }
        if (t.text[0] == '$' || t.text[0] == '#') return;
        int depth = 0;
        while (i_ < s_.size() && !startsComment())
        {
            const char c = s_[i_];
            if (c == '(') ++depth;
            else if (c == ')')
            {
                if (depth == 0) break;
                --depth;
            }
            else if (isDelimiter(c)) break;
            t.text += c;
            ++i_;
        }
    }

    // "#eval{ expr }" -> one eval token with the raw expression (braces balanced)
    void readEval(LexToken& t)
    {
        std::size_t j = i_;
        int lines = 0;
        while (j < s_.size() && (s_[j] == ' ' || s_[j] == '\t' || s_[j] == '\n' || s_[j] == '\r'))
        {
            if (s_[j] == '\n') ++lines;
            ++j;
        }
        if (j >= s_.size() || s_[j] != '{') return;  // "#eval "expr"" form: parser handles it
        line_ += lines;
        i_ = j + 1;
        int depth = 1;
        const std::size_t start = i_;
        for (;;)
        {
            if (i_ >= s_.size())
                fail("Syntax error", "unterminated #eval{ (opened at line " + std::to_string(t.line) +
                                         "; expected a closing '}')", t.line);
            const char c = s_[i_];
            if (c == '{') ++depth;
            else if (c == '}' && --depth == 0) break;
            else if (c == '\n') ++line_;
            ++i_;
        }
        t.kind = LexToken::Kind::eval;
        t.text = s_.substr(start, i_ - start);
        ++i_;
        t.lastLine = line_;
    }

    const std::string& s_;
    const std::string& file_;
    std::size_t i_ = 0;
    int line_ = 1;
};
}

std::vector<LexToken> tokenize(const std::string& text, const std::string& file)
{
    return Lexer(text, file).run();
}

bool isPlainWord(const std::string& text)
{
    if (text.empty() || text[0] == '$' || text[0] == '#') return false;
    try
    {
        const auto toks = tokenize(text, "");
        return toks.size() == 2 && toks[0].kind == LexToken::Kind::word && toks[0].text == text;
    }
    catch (const FatalError&)
    {
        return false;
    }
}
}
