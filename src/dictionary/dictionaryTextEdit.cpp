// Text edits: find where the entry (or its scope's block) is written, splice
// the text, read it again and check it (dictionaryEditCheck.H).
#include "dictionaryTextEdit.H"
#include "dictionaryEditCheck.H"
#include "dictionaryParser.H"
#include "dictionaryValue.H"
#include <algorithm>
#include <cctype>

namespace sph
{
namespace
{
const std::string indentStep = "    ";  // when the scope shows none

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

bool writtenIn(const Entry& e, const std::string& path) { return e.span.known() && e.span.file == path; }
bool writtenIn(const Dictionary& d, const std::string& path)
{
    return d.textSpan().known() && d.textSpan().file == path;
}

std::size_t lineStart(const std::string& text, std::size_t pos)
{
    const std::size_t newline = pos == 0 ? std::string::npos : text.rfind('\n', pos - 1);
    return newline == std::string::npos ? 0 : newline + 1;
}

bool blankBetween(const std::string& text, std::size_t from, std::size_t to)
{
    return std::all_of(text.begin() + from, text.begin() + to, isBlank);
}

std::string indentOf(const std::string& text, std::size_t pos)
{
    const std::size_t start = lineStart(text, pos);
    std::size_t k = start;
    while (k < pos && (text[k] == ' ' || text[k] == '\t')) ++k;
    return text.substr(start, k - start);
}

int lineOf(const std::string& text, std::size_t pos)
{
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
}

std::string trimmed(const std::string& s)
{
    const std::size_t first = s.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) return "";
    return s.substr(first, s.find_last_not_of(" \t\r\n") + 1 - first);
}

std::string joined(const std::vector<std::string>& items)
{
    std::string out;
    for (const auto& s : items) out += (out.empty() ? "" : " ") + s;
    return out;
}

// Where an entry not written in the file comes from, for notes and errors.
std::string origin(const Entry& e)
{
    return e.span.known() ? "defined at " + e.where.str()
                          : "a $variable copy (or splice) of the entry at " + e.where.str();
}

// The text of the entry parts[from..]: its parents from 'from' on as blocks around it.
struct NewEntry
{
    const std::vector<std::string>& parts;
    std::size_t from;
    const std::string& value;

    std::string leaf() const { return keywordText(parts.back()) + (value.empty() ? "" : " " + value) + ";"; }

    std::string lines(const std::string& indent, const std::string& unit) const
    {
        std::string out, pad = indent;
        for (std::size_t k = from; k + 1 < parts.size(); ++k, pad += unit)
            out += pad + keywordText(parts[k]) + "\n" + pad + "{\n";
        out += pad + leaf() + "\n";
        for (std::size_t k = from; k + 1 < parts.size(); ++k)
        {
            pad.erase(pad.size() - unit.size());
            out += pad + "}\n";
        }
        return out;
    }

    std::string inlineText() const
    {
        std::string open, close;
        for (std::size_t k = from; k + 1 < parts.size(); ++k)
        {
            open += keywordText(parts[k]) + " { ";
            close += " }";
        }
        return open + leaf() + close;
    }
};

struct Candidate
{
    std::string text;
    int line;  // where the edit starts
};

// The new entry at the end of block, or of the file if block is null. In a
// block whose '}' has a line to itself it gets lines of its own, indented as
// the block's entries are; else it goes inline before the '}'.
Candidate insertAtEnd(const std::string& text, const Dictionary* block, const NewEntry& entry,
                      const std::string& path)
{
    if (!block)
    {
        std::string out = text;
        if (!out.empty() && out.back() != '\n') out += '\n';
        const int line = lineOf(out, out.size());
        return {out + entry.lines("", indentStep), line};
    }
    const TextSpan& span = block->textSpan();
    const std::size_t close = span.valueEnd - 1;
    const std::size_t closeLine = lineStart(text, close);
    if (!blankBetween(text, closeLine, close))
    {
        const std::string space = std::isspace(static_cast<unsigned char>(text[close - 1])) ? "" : " ";
        return {text.substr(0, close) + space + entry.inlineText() + " " + text.substr(close), lineOf(text, close)};
    }
    const std::string braceIndent = indentOf(text, close);
    std::string inner = braceIndent + indentStep;
    for (const Entry& e : block->entries())
        if (writtenIn(e, path) && e.span.begin > span.valueBegin && e.span.end <= close &&
            blankBetween(text, lineStart(text, e.span.begin), e.span.begin))
        {
            inner = indentOf(text, e.span.begin);
            break;
        }
    const bool nested = inner.size() > braceIndent.size() && inner.compare(0, braceIndent.size(), braceIndent) == 0;
    const std::string unit = nested ? inner.substr(braceIndent.size()) : indentStep;
    return {text.substr(0, closeLine) + entry.lines(inner, unit) + text.substr(closeLine), lineOf(text, closeLine)};
}

// The entry's value text replaced; a block by a value gains its ';', a value
// by a block loses it.
std::string replacedValue(const std::string& text, const Entry& e, const std::string& value)
{
    const TextSpan& s = e.span;
    const bool oldBlock = text[s.valueBegin] == '{';
    const bool newBlock = !value.empty() && value[0] == '{';
    const std::string head = text.substr(0, s.valueBegin);
    const std::string space = s.valueBegin == s.valueEnd && !value.empty() ? " " : "";
    if (oldBlock && !newBlock) return head + value + ";" + text.substr(s.valueEnd);
    if (!oldBlock && newBlock) return head + space + value + text.substr(s.end);
    return head + space + value + text.substr(s.valueEnd);
}

// The entry's text deleted: its whole lines (and a trailing // comment) when
// nothing else is on them, else the span and the blanks after it.
std::string deleted(const std::string& text, const TextSpan& s)
{
    const std::size_t first = lineStart(text, s.begin);
    std::size_t after = s.end;
    while (after < text.size() && isBlank(text[after])) ++after;
    if (text.compare(after, 2, "//") == 0) after = std::min(text.find('\n', after), text.size());
    if (blankBetween(text, first, s.begin) && (after == text.size() || text[after] == '\n'))
        return text.substr(0, first) + text.substr(std::min(after + 1, text.size()));
    std::size_t stop = s.end;
    while (stop < text.size() && isBlank(text[stop])) ++stop;
    return text.substr(0, s.begin) + text.substr(stop);
}

[[noreturn]] void checkFailed(const std::string& path, const std::string& key, const std::string& why)
{
    throw FatalError("Edit check failed",
                     "editing '" + key + "' in " + path + ": " + why + "; the file is left unchanged",
                     SourceLocation{path, 0, 0});
}

Dictionary readEdited(const std::string& path, const std::string& text, const std::string& key,
                      const std::string& etcDir)
{
    try
    {
        return Dictionary::parseString(text, path, etcDir);
    }
    catch (const FatalError& e)
    {
        checkFailed(path, key, "the edited file would not read (" + e.title() + ": " + e.message() +
                                   (e.where().str().empty() ? "" : " at " + e.where().str()) + ")");
    }
}

TextEdit checked(const std::string& path, std::string edited, const Dictionary& expected, const std::string& key,
                 const std::string& etcDir, std::vector<std::string> notes)
{
    const std::vector<std::string> followed = checkEdit(expected, readEdited(path, edited, key, etcDir), key, path);
    if (!followed.empty())
        notes.push_back("note: entries using '" + key + "' changed with it: " + joined(followed));
    return {std::move(edited), std::move(notes)};
}

// The line of a '#remove' directive in text that names word (as '#remove word'
// or in '#remove (a word b)'), 0 if none.
int removeDirectiveLine(const std::string& text, const std::string& word)
{
    for (std::size_t at = text.find("#remove"); at != std::string::npos; at = text.find("#remove", at + 7))
    {
        std::size_t k = at + 7;
        while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) ++k;
        const bool list = k < text.size() && text[k] == '(';
        const std::size_t end = list ? text.find(')', k) : text.find_first_of(" \t\r\n;", k);
        std::string names = text.substr(list ? k + 1 : k, end == std::string::npos ? std::string::npos
                                                                                    : end - (list ? k + 1 : k));
        std::replace_if(names.begin(), names.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); },
                        ' ');
        for (const std::string& name : splitString(names, ' '))
            if (name == word) return lineOf(text, at);
    }
    return 0;
}

TextEdit setOrAdd(const std::string& path, const std::string& text, const std::string& key,
                  const std::string& valueText, const std::string& etcDir, bool add)
{
    const std::string value = trimmed(valueText);
    const Dictionary before = Dictionary::parseString(text, path, etcDir);
    // A variable the file drops again with #remove (a tutorial's geometry
    // parameter) is not in the result: appending it after the #remove would
    // leave an entry the file's reader does not know, and the entries that
    // used it unchanged.
    if (!add && !before.lookupScoped(key))
        if (const int line = removeDirectiveLine(text, key))
            throw FatalError("Cannot set", "'" + key + "' is dropped again by the #remove at " + path + ":" +
                                               std::to_string(line) + "; the entries above that line use it, so set "
                                               "it where it is defined in the file's text",
                             SourceLocation{path, line, line});
    Dictionary expected = before;
    if (add) expected.add(key, value);
    else expected.set(key, value);
    const Entry* existing = before.lookupScoped(key);
    const std::vector<std::string> parts = splitString(key, '/');

    // The deepest scope whose block is written in this file, and the parts below it.
    const Dictionary* block = nullptr;
    std::size_t from = 0;
    for (const Dictionary* scope = &before; from + 1 < parts.size(); ++from)
    {
        const Dictionary* sub = from == 0 && parts[0] == "FoamFile" ? before.header() : nullptr;
        if (!sub)
        {
            const Entry* e = scope->findEntry(parts[from]);
            sub = e && e->isDict() ? e->dict.get() : nullptr;
        }
        if (!sub || !writtenIn(*sub, path)) break;
        scope = block = sub;
    }

    // In order of preference: in place; at the end of that scope; at the end of the file.
    std::vector<Candidate> candidates;
    const bool inPlace = existing && writtenIn(*existing, path);
    if (inPlace) candidates.push_back({replacedValue(text, *existing, value), existing->where.firstLine});
    candidates.push_back(insertAtEnd(text, block, NewEntry{parts, from, value}, path));
    if (block) candidates.push_back(insertAtEnd(text, nullptr, NewEntry{parts, 0, value}, path));

    std::vector<FatalError> failures;
    for (std::size_t k = 0; k < candidates.size(); ++k)
    {
        std::vector<std::string> notes;
        const std::string appended = "appended an overriding entry to " + path + " at line " +
                                     std::to_string(candidates[k].line);
        if (inPlace && k > 0)
            notes.push_back("note: '" + key + "' written at " + existing->where.str() +
                            " would not read as the new value there; " + appended);
        else if (existing && !inPlace)
            notes.push_back("note: '" + key + "' is " + origin(*existing) + "; " + appended);
        try
        {
            return checked(path, candidates[k].text, expected, key, etcDir, std::move(notes));
        }
        catch (const FatalError& e)
        {
            failures.push_back(e);
        }
    }
    throw failures.front();
}
}

std::string readFileText(const std::string& path) { return readDictionaryText(path, SourceLocation{path, 0, 0}); }

TextEdit setInText(const std::string& path, const std::string& text, const std::string& scopedKey,
                   const std::string& valueText, const std::string& etcDir)
{
    return setOrAdd(path, text, scopedKey, valueText, etcDir, false);
}

TextEdit addInText(const std::string& path, const std::string& text, const std::string& scopedKey,
                   const std::string& valueText, const std::string& etcDir)
{
    return setOrAdd(path, text, scopedKey, valueText, etcDir, true);
}

TextEdit removeInText(const std::string& path, const std::string& text, const std::string& scopedKey,
                      const std::string& etcDir)
{
    Dictionary current = Dictionary::parseString(text, path, etcDir);
    Dictionary expected = current;
    expected.remove(scopedKey);
    // an earlier definition in the file would show again: remove it too
    std::string edited = text, deletedAt;
    while (const Entry* e = current.lookupScoped(scopedKey))
    {
        if (!writtenIn(*e, path))
            throw FatalError("Cannot remove", "cannot remove '" + scopedKey + "' from " + path + ": " +
                                                  (deletedAt.empty() ? "it is " : "without its text at " + deletedAt + " it is still ") +
                                                  origin(*e) + ", not written in " + path +
                                                  " (edit the file where it is defined)",
                             e->where);
        deletedAt += (deletedAt.empty() ? "" : ", ") + e->where.str();
        edited = deleted(edited, e->span);
        current = readEdited(path, edited, scopedKey, etcDir);
    }
    return checked(path, std::move(edited), expected, scopedKey, etcDir, {});
}
}
