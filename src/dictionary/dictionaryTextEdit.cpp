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

// A '#remove' directive that names a word: the directive's text [begin, end),
// the name's, and whether it is the only name it drops.
struct RemoveDirective
{
    std::size_t begin, end, nameBegin;
    bool onlyName;
};

std::vector<RemoveDirective> removeDirectivesNaming(const std::string& text, const std::string& word)
{
    std::vector<RemoveDirective> found;
    for (std::size_t at = text.find("#remove"); at != std::string::npos; at = text.find("#remove", at + 7))
    {
        std::size_t k = at + 7;
        while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) ++k;
        const bool list = k < text.size() && text[k] == '(';
        const std::size_t namesEnd = std::min(list ? text.find(')', k) : text.find_first_of(" \t\r\n;", k), text.size());
        std::vector<std::pair<std::size_t, std::size_t>> names;  // [begin, end) of each name
        for (std::size_t n = list ? k + 1 : k; n < namesEnd;)
        {
            while (n < namesEnd && std::isspace(static_cast<unsigned char>(text[n]))) ++n;
            std::size_t e = n;
            while (e < namesEnd && !std::isspace(static_cast<unsigned char>(text[e]))) ++e;
            if (e > n) names.emplace_back(n, e);
            n = e;
        }
        for (const auto& [n, e] : names)
            if (text.compare(n, e - n, word) == 0)
                found.push_back({at, std::min(list ? namesEnd + 1 : namesEnd, text.size()), n, names.size() == 1});
    }
    return found;
}

// text as if its #remove directives did not name word: the name (or a
// directive that drops nothing else) overwritten with blanks, so that every
// other offset stays as it is
std::string withoutRemoveOf(std::string text, const std::string& word)
{
    for (const RemoveDirective& d : removeDirectivesNaming(text, word))
    {
        if (d.onlyName) std::fill(text.begin() + d.begin, text.begin() + d.end, ' ');
        else std::fill(text.begin() + d.nameBegin, text.begin() + d.nameBegin + word.size(), ' ');
    }
    return text;
}

// A variable the file drops again with #remove (a tutorial's geometry
// parameter, used by the entries above the #remove) is set where the file
// defines it; the #remove stays. The check reads the edited text as if the
// #remove spared the variable, so the entries that use it are seen to follow.
TextEdit setRemovedVariable(const std::string& path, const std::string& text, const std::string& key,
                            const std::string& value, const std::string& etcDir, int removeLine)
{
    const Dictionary keptBefore = *readSparing(path, text, key, etcDir);
    const Entry* existing = keptBefore.lookupScoped(key);
    if (!existing || !writtenIn(*existing, path))
        throw FatalError("Cannot set",
                         "'" + key + "' is dropped by the #remove at " + path + ":" + std::to_string(removeLine) +
                             " and is not defined in this file's text above it; set it where it is defined",
                         SourceLocation{path, removeLine, removeLine});
    Dictionary expected = keptBefore;
    expected.set(key, value);
    const std::string edited = replacedValue(text, *existing, value);
    readEdited(path, edited, key, etcDir);
    TextEdit e = checked(path, withoutRemoveOf(edited, key), expected, key, etcDir, {});
    e.text = edited;
    return e;
}

TextEdit setOrAdd(const std::string& path, const std::string& text, const std::string& key,
                  const std::string& valueText, const std::string& etcDir, bool add)
{
    const std::string value = trimmed(valueText);
    const Dictionary before = Dictionary::parseString(text, path, etcDir);
    // A variable the file drops again with #remove is not in the result:
    // appending it after the #remove would leave an entry the file's reader
    // does not know, and the entries that used it unchanged.
    if (!add && !before.lookupScoped(key))
    {
        const std::vector<RemoveDirective> removes = removeDirectivesNaming(text, key);
        if (!removes.empty())
            return setRemovedVariable(path, text, key, value, etcDir, lineOf(text, removes.front().begin));
    }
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

std::optional<Dictionary> readSparing(const std::string& path, const std::string& text, const std::string& key,
                                      const std::string& etcDir)
{
    if (removeDirectivesNaming(text, key).empty()) return std::nullopt;
    return Dictionary::parseString(withoutRemoveOf(text, key), path, etcDir);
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
