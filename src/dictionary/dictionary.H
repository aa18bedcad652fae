// OpenFOAM-syntax dictionaries: reading, typed look-up with clear errors,
// editing and writing. Host-only (never included by device code).
//
// Syntax: FoamFile header; keyword/value entries ending in ';'; sub-dictionaries
// { }; lists ( ), N( ), N{v}; vectors (x y z); words, "strings", numbers,
// booleans (yes/no/on/off/true/false); // and /* */ comments; #include "file"
// (relative to the including file), #includeIfPresent, #includeEtc (from the
// suite's etc/); $var, ${var}, scoped $a/b, $../x, $:top.x; $dict; splicing;
// #remove; #eval{ } arithmetic; dimensioned values [0 1 -1 0 0 0 0] v.
//
// Expansion happens while reading: a Dictionary holds plain values only.
// '$a/b' is entry b of sub-dictionary a, a searched from the current scope
// upward; '$../x' starts in the parent; '$:a.b' and '$/a/b' at the top.
// A later entry replaces an earlier one of the same keyword; two
// sub-dictionaries of the same keyword merge. Guards: 64 levels of nesting,
// 16 nested #includes, 1e6 tokens of $var expansion, 16 MiB per file.
// Entries read straight from a file's text remember where they are written
// (Entry::span), so sphDictionary can edit the text in place
// (dictionaryTextEdit.H).
#pragma once
#include "sphCore/fatalError.H"
#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace sph
{
// SI dimension exponents: mass, length, time, temperature, moles, current, luminosity
using Dimension = std::array<int, 7>;
inline constexpr Dimension dimless{0, 0, 0, 0, 0, 0, 0};
inline constexpr Dimension dimLength{0, 1, 0, 0, 0, 0, 0};
inline constexpr Dimension dimTime{0, 0, 1, 0, 0, 0, 0};
inline constexpr Dimension dimVelocity{0, 1, -1, 0, 0, 0, 0};
inline constexpr Dimension dimAcceleration{0, 1, -2, 0, 0, 0, 0};
inline constexpr Dimension dimDensity{1, -3, 0, 0, 0, 0, 0};
inline constexpr Dimension dimPressure{1, -1, -2, 0, 0, 0, 0};     // also stress, modulus
inline constexpr Dimension dimDynViscosity{1, -1, -1, 0, 0, 0, 0};

// One token of a value: a word, a quoted string, a number, or punctuation
// ( ) { } [ ] ; ... kept so values can be re-parsed by type and re-written.
struct Token
{
    enum class Kind { word, string, number, punctuation };
    Kind kind = Kind::word;
    std::string text;  // as written (numbers keep their spelling, strings unquoted)
    double number = 0; // for Kind::number
    int line = 0;      // 1-based line of the token in its file
};

class Dictionary;

// Where an entry is written, as byte offsets into its file's text. Known only
// for entries read straight from text; entries made by a $variable copy, by
// splicing or by editing in memory have none.
struct TextSpan
{
    static constexpr std::size_t none = static_cast<std::size_t>(-1);
    std::string file;               // the file whose text the offsets index
    std::size_t begin = none;       // the keyword's first character
    std::size_t valueBegin = none;  // the value's first character (the '{' of a block)
    std::size_t valueEnd = none;    // one past the value's last character (the '}' of a block)
    std::size_t end = none;         // one past the terminating ';' (the '}' of a block)
    bool known() const { return begin != none; }
};

// A keyword's entry: either a sub-dictionary or a token stream value.
struct Entry
{
    std::string keyword;
    SourceLocation where;              // file and line range of the whole entry
    std::vector<Token> tokens;         // value tokens (without the trailing ';')
    std::shared_ptr<Dictionary> dict;  // non-null for a sub-dictionary entry
    TextSpan span;                     // its text in where.file, if read from there
    bool expanded = false;             // the value came (partly) from $variables, #eval or a copy
    bool isDict() const { return dict != nullptr; }
};

class Dictionary
{
public:
    Dictionary() = default;
    // Copies are deep and detached (no parent); moves keep the parent.
    Dictionary(const Dictionary& other);
    Dictionary(Dictionary&& other) noexcept;
    Dictionary& operator=(const Dictionary& other);
    Dictionary& operator=(Dictionary&& other) noexcept;
    ~Dictionary() = default;

    // Reads and fully expands a file (includes, $vars, #eval, #remove).
    // etcDir: the directory #includeEtc searches (default: SPH_ETC_DIR env or the
    // etc/ compiled into the build). Errors throw FatalError with file:line.
    static Dictionary readFile(const std::string& path, const std::string& etcDir = "");
    // Parses text as if it were a file called name (for tests and the fuzzer).
    static Dictionary parseString(const std::string& text, const std::string& name = "<string>",
                                  const std::string& etcDir = "");

    // Name of this dictionary as a scope path ("" top, "solids/plate" ...), and its file
    const std::string& scopeName() const { return scope_; }
    const std::string& fileName() const { return file_; }
    SourceLocation where() const { return where_; }
    // The text of the entry whose { } block this dictionary was read from (the
    // FoamFile header's too; the last block of merged ones); unknown for the
    // top level and for copies.
    const TextSpan& textSpan() const { return text_; }
    // The FoamFile header of the top-level file (nullptr if it had none);
    // kept apart from the entries, as OpenFOAM does, and written by toString().
    const Dictionary* header() const { return header_.get(); }
    // "dictionary 'solids/plate' of <file>" or "top-level dictionary of <file>"
    std::string describe() const;

    // --- look-up ------------------------------------------------------------
    bool found(const std::string& key) const;           // key in this dictionary
    bool isDict(const std::string& key) const;
    const Entry* findEntry(const std::string& key) const;  // nullptr if absent
    const Entry& entry(const std::string& key) const;      // error if absent
    std::vector<std::string> keys() const;                 // in file order
    const std::vector<Entry>& entries() const { return entries_; }  // in file order
    const Dictionary& subDict(const std::string& key) const;  // error if absent or not a dict
    Dictionary* subDictPtr(const std::string& key);            // nullptr if absent

    // Typed getters. Each error names keyword, dictionary file and line, and
    // what was expected. A dimensioned value "[0 1 -1 0 0 0 0] 2.5" is accepted
    // for the scalar/vector getters; if dim is given and the entry carries
    // dimensions they must match, else it is an error.
    double getScalar(const std::string& key, const Dimension* dim = nullptr) const;
    double getScalarOr(const std::string& key, double deflt, const Dimension* dim = nullptr) const;
    // positive/ranged helpers: error "expected a number > 0" etc.
    double getPositive(const std::string& key, const Dimension* dim = nullptr) const;
    long getInt(const std::string& key) const;
    long getIntOr(const std::string& key, long deflt) const;
    bool getBool(const std::string& key) const;
    bool getBoolOr(const std::string& key, bool deflt) const;
    std::string getWord(const std::string& key) const;   // word or quoted string
    std::string getWordOr(const std::string& key, const std::string& deflt) const;
    // word that must be one of 'valid': error lists them, with "did you mean"
    std::string getChoice(const std::string& key, const std::vector<std::string>& valid) const;
    std::string getChoiceOr(const std::string& key, const std::vector<std::string>& valid,
                            const std::string& deflt) const;
    std::array<double, 3> getVector(const std::string& key, const Dimension* dim = nullptr) const;
    std::array<double, 3> getVectorOr(const std::string& key, const std::array<double, 3>& deflt,
                                      const Dimension* dim = nullptr) const;
    std::vector<double> getScalarList(const std::string& key) const;   // ( 1 2 3 ), 3(1 2 3), 3{1}
    std::vector<std::string> getWordList(const std::string& key) const;
    std::vector<std::array<double, 3>> getVectorList(const std::string& key) const;

    // Every keyword of this dictionary must be in 'allowed' (sub-dictionary
    // names included); otherwise FatalError "Unknown keyword 'x' in <scope>
    // ... did you mean 'y'?" at the entry's file:line. FoamFile is always allowed.
    void checkKeywords(const std::vector<std::string>& allowed) const;

    // Throws a FatalError located at key's entry (or at this dictionary if key absent).
    [[noreturn]] void fail(const std::string& key, const std::string& message) const;

    // --- editing (sphDictionary, defaults, parameter sweeps) ----------------
    // Scoped keys use '/' ("solids/plate/E"). set() replaces or adds; value is
    // parsed as OpenFOAM value text ("0.001", "(0 0 -9.81)", "{ type x; }").
    void set(const std::string& scopedKey, const std::string& valueText);
    void add(const std::string& scopedKey, const std::string& valueText);  // error if exists
    void remove(const std::string& scopedKey);                             // error if absent
    // the entry at a scoped key; nullptr if absent
    const Entry* lookupScoped(const std::string& scopedKey) const;

    // --- writing ------------------------------------------------------------
    // OpenFOAM-formatted text of the whole dictionary (expanded form).
    std::string toString() const;
    // text of one entry's value ("0.001", "(0 0 -9.81)", or the sub-dict block)
    static std::string valueText(const Entry& e);
    // Writes toString() to path through a temporary file and a rename, so a
    // failed write never leaves a half-written file.
    void writeFile(const std::string& path) const;

private:
    friend class DictionaryParser;
    void adoptChildren();                      // children's parent_ := this
    void rescope(const std::string& scope);    // rename this scope and below
    Dictionary* descend(const std::string& scopedKey, std::string& leaf, bool create);
    std::string scope_, file_;
    SourceLocation where_;
    TextSpan text_;
    std::vector<Entry> entries_;
    Dictionary* parent_ = nullptr;
    std::shared_ptr<Dictionary> header_;
};

// Closest string to 'word' among 'candidates' by edit distance ("" if none is close).
std::string nearestWord(const std::string& word, const std::vector<std::string>& candidates);
}
