// Builds a Dictionary from tokens, expanding #include, $var, splicing,
// #remove and #eval as it goes. Guards nesting depth, include depth and the
// size of $var expansion so no input can recurse or grow without bound.
#pragma once
#include "dictionary.H"
#include "dictionaryLexer.H"
#include <cstddef>
#include <string>
#include <vector>

namespace sph
{
class DictionaryParser
{
public:
    explicit DictionaryParser(const std::string& etcDir);

    // Fills top with the entries of text, read as the file 'file' (a real
    // path, or a name like "<string>" whose includes are relative to the
    // working directory).
    void parseMain(Dictionary& top, const std::string& text, const std::string& file);

    // One value for Dictionary::set/add, with $vars resolved from scope upward.
    Entry parseValue(Dictionary& scope, const std::string& key, const std::string& text);

private:
    struct Source
    {
        std::vector<LexToken> tokens;
        std::size_t pos = 0;
        std::string file;
        bool keepsHeader = false;  // the file whose FoamFile header is kept
        const LexToken& peek() const { return tokens[pos]; }
    };

    int parseEntries(Dictionary& d, Source& s, const LexToken* open, int depth);
    void keywordEntry(Dictionary& d, Source& s, bool sourceTop, int depth);
    void readValue(Dictionary& d, Source& s, Entry& e);
    void directive(Dictionary& d, Source& s, int depth);
    void include(Dictionary& d, const Source& s, const LexToken& directive, const std::string& name,
                 int depth);
    void splice(Dictionary& d, Source& s);

    const Entry& variable(const Dictionary& d, const std::string& reference,
                          const SourceLocation& where) const;
    Token evaluate(const Dictionary& d, const std::string& expression, const SourceLocation& where);
    std::shared_ptr<Dictionary> copyInto(const Dictionary& source, Dictionary& parent,
                                         const std::string& keyword, const SourceLocation& where);
    void charge(std::size_t tokens, const SourceLocation& where);

    static void addEntry(Dictionary& d, Entry e);
    // d and below no longer stand for text (their spans are cleared); copied: mark them expanded
    static void forgetText(Dictionary& d, bool copied);
    static std::size_t countTokens(const Dictionary& d);
    static int nestingBelow(const Dictionary& d);  // levels of sub-dictionaries below d

    std::string etcDir_;
    std::vector<std::string> includeStack_;
    std::size_t expanded_ = 0;
};

// Every file the parser reads goes through this: regular files only, bounded size.
std::string readDictionaryText(const std::string& path, const SourceLocation& requestedAt);

// "a/b/c" -> {"a", "b", "c"}; empty parts are kept ("a//b" -> {"a", "", "b"})
std::vector<std::string> splitString(const std::string& s, char separator);

// Shortest decimal text that reads back as exactly v.
std::string formatNumber(double v);
}
