#include "dictionaryParser.H"
#include "dictionaryEval.H"
#include "dictionaryValue.H"
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace sph
{
namespace
{
constexpr int maxNesting = 64;              // sub-dictionaries and #includes together
constexpr std::size_t maxIncludeDepth = 16;
constexpr std::size_t maxExpansion = 1000000;   // tokens copied by $var and splicing
constexpr std::uintmax_t maxFileSize = 16u << 20;

std::string join(const std::string& scope, const std::string& key)
{
    return scope.empty() ? key : scope + "/" + key;
}

}

std::vector<std::string> splitString(const std::string& s, char sep)
{
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (;;)
    {
        const std::size_t k = s.find(sep, start);
        parts.push_back(s.substr(start, k == std::string::npos ? std::string::npos : k - start));
        if (k == std::string::npos) return parts;
        start = k + 1;
    }
}

namespace
{

std::string inQuotes(const std::string& s) { return "'" + s + "'"; }
}

std::string readDictionaryText(const std::string& path, const SourceLocation& requestedAt)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
        throw FatalError("Cannot read file", "cannot open " + inQuotes(path) + " (no such regular file)",
                         requestedAt);
    const std::uintmax_t size = fs::file_size(path, ec);
    if (ec || size > maxFileSize)
        throw FatalError("Cannot read file", inQuotes(path) + " is larger than 16 MiB or unreadable",
                         requestedAt);
    std::ifstream in(path, std::ios::binary);
    std::string text;
    char buf[65536];
    while (in && text.size() <= maxFileSize)
    {
        in.read(buf, sizeof buf);
        text.append(buf, static_cast<std::size_t>(in.gcount()));
    }
    if (in.bad() || text.size() > maxFileSize)
        throw FatalError("Cannot read file", "cannot read " + inQuotes(path), requestedAt);
    return text;
}

std::string formatNumber(double v)
{
    char buf[40];
    for (int precision = 15; precision <= 17; ++precision)
    {
        std::snprintf(buf, sizeof buf, "%.*g", precision, v);
        if (std::strtod(buf, nullptr) == v) break;
    }
    return buf;
}

DictionaryParser::DictionaryParser(const std::string& etcDir) : etcDir_(etcDir)
{
    if (etcDir_.empty())
    {
        if (const char* env = std::getenv("SPH_ETC_DIR")) etcDir_ = env;
#ifdef SPH_ETC_DIR
        else etcDir_ = SPH_ETC_DIR;
#endif
    }
}

void DictionaryParser::parseMain(Dictionary& top, const std::string& text, const std::string& file)
{
    top.file_ = file;
    top.scope_.clear();
    top.parent_ = nullptr;
    Source s{tokenize(text, file), 0, file, true};
    std::error_code ec;
    const auto canonical = std::filesystem::weakly_canonical(file, ec);
    if (!ec && std::filesystem::is_regular_file(canonical, ec)) includeStack_.push_back(canonical.string());
    const int last = parseEntries(top, s, nullptr, 0);
    top.where_ = SourceLocation{file, 1, last};
}

Entry DictionaryParser::parseValue(Dictionary& scope, const std::string& key, const std::string& text)
{
    const std::string name = "<value of " + join(scope.scope_, key) + ">";
    Dictionary holder;
    holder.scope_ = scope.scope_;
    holder.file_ = name;
    holder.parent_ = &scope;
    Source s{tokenize(text, name), 0, name, false};
    LexToken keyword;
    keyword.kind = LexToken::Kind::string;
    keyword.text = key;
    keyword.line = keyword.lastLine = 1;
    LexToken semicolon = keyword;
    semicolon.kind = LexToken::Kind::punctuation;
    semicolon.text = ";";
    semicolon.line = semicolon.lastLine = s.tokens.back().line;
    s.tokens.insert(s.tokens.begin(), keyword);
    s.tokens.insert(s.tokens.end() - 1, semicolon);
    keywordEntry(holder, s, false, 0);
    if (s.peek().is(';')) ++s.pos;
    if (s.peek().kind != LexToken::Kind::end || holder.entries_.size() != 1)
        throw FatalError("Bad value", "the value for " + inQuotes(join(scope.scope_, key)) +
                                          " must be one value or one { } block, got '" + text + "'",
                         SourceLocation{name, 1, s.tokens.back().line});
    Entry e = std::move(holder.entries_.front());
    e.span = TextSpan{};  // offsets into the value text, not into a file
    if (e.isDict())
    {
        forgetText(*e.dict, false);
        e.dict->parent_ = &scope;
        e.dict->rescope(join(scope.scope_, key));
    }
    return e;
}

int DictionaryParser::parseEntries(Dictionary& d, Source& s, const LexToken* open, int depth)
{
    if (depth > maxNesting)
        throw FatalError("Syntax error", "dictionaries and #includes nested deeper than " +
                                             std::to_string(maxNesting) + " levels",
                         SourceLocation{s.file, s.peek().line, s.peek().line});
    for (;;)
    {
        const LexToken& t = s.peek();
        const SourceLocation here{s.file, t.line, t.lastLine};
        if (t.kind == LexToken::Kind::end)
        {
            if (open)
                throw FatalError("Syntax error", "missing '}' closing " + d.describe() + " opened at line " +
                                                     std::to_string(open->line) + " (unbalanced braces)",
                                 SourceLocation{s.file, open->line, t.line});
            return t.line;
        }
        if (t.is('}'))
        {
            if (!open)
                throw FatalError("Syntax error", "unmatched '}': no dictionary is open here (unbalanced braces)",
                                 here);
            ++s.pos;
            return t.line;
        }
        if (t.is(';')) { ++s.pos; continue; }
        if (t.kind == LexToken::Kind::word && t.text[0] == '#') directive(d, s, depth);
        else if (t.kind == LexToken::Kind::word && t.text[0] == '$') splice(d, s);
        else if (t.kind == LexToken::Kind::word || t.kind == LexToken::Kind::string)
            keywordEntry(d, s, open == nullptr, depth);
        else if (t.kind == LexToken::Kind::eval)
            throw FatalError("Syntax error", "#eval{ } stands where a keyword was expected; it is only "
                                             "allowed in a value ('key #eval{ 2*$x };')", here);
        else
            throw FatalError("Syntax error", "expected a keyword, got '" + t.text + "'", here);
    }
}

void DictionaryParser::keywordEntry(Dictionary& d, Source& s, bool sourceTop, int depth)
{
    const LexToken key = s.tokens[s.pos++];
    const LexToken& next = s.peek();
    Entry e;
    e.keyword = key.text;
    e.span.file = s.file;
    e.span.begin = key.offset;
    if (next.is('{'))
    {
        e.span.valueBegin = next.offset;
        ++s.pos;
        auto child = std::make_shared<Dictionary>();
        child->scope_ = join(d.scope_, key.text);
        child->file_ = s.file;
        child->parent_ = &d;
        const int last = parseEntries(*child, s, &next, depth + 1);
        child->where_ = SourceLocation{s.file, key.line, last};
        e.span.valueEnd = e.span.end = s.tokens[s.pos - 1].endOffset;  // past the '}'
        child->text_ = e.span;
        e.where = child->where_;
        e.dict = std::move(child);
    }
    else
    {
        e.where = SourceLocation{s.file, key.line, key.line};
        readValue(d, s, e);
    }
    if (sourceTop && e.keyword == "FoamFile" && e.isDict())
    {
        // the main file's header is kept apart; headers of included files are dropped
        if (!s.keepsHeader) return;
        if (!d.header_)
        {
            d.header_ = e.dict;
            d.header_->parent_ = nullptr;
        }
        else
        {
            d.header_->text_ = e.dict->text_;
            for (auto& sub : e.dict->entries_) addEntry(*d.header_, std::move(sub));
        }
        return;
    }
    addEntry(d, std::move(e));
}

void DictionaryParser::readValue(Dictionary& d, Source& s, Entry& e)
{
    std::vector<const LexToken*> open;
    const auto fail = [&](const std::string& what, int lastLine) {
        throw FatalError("Syntax error", what, SourceLocation{s.file, e.where.firstLine, lastLine});
    };
    const std::string ofKey = " in the value of keyword " + inQuotes(e.keyword);
    e.span.valueBegin = s.peek().offset;
    std::size_t valueEnd = e.span.valueBegin;  // past the last value token read so far
    for (;;)
    {
        const LexToken& t = s.peek();
        if (t.kind == LexToken::Kind::end)
        {
            if (!open.empty())
                fail("'" + open.back()->text + "' opened at line " + std::to_string(open.back()->line) +
                         " is never closed" + ofKey, t.line);
            fail("missing ';' after the value of keyword " + inQuotes(e.keyword) + " (reached the end of the file)",
                 t.line);
        }
        ++s.pos;
        const SourceLocation here{s.file, t.line, t.lastLine};
        if (t.kind == LexToken::Kind::punctuation)
        {
            const char c = t.text[0];
            if (c == ';' && open.empty())
            {
                e.where.lastLine = t.line;
                e.span.valueEnd = valueEnd;
                e.span.end = t.endOffset;
                return;
            }
            valueEnd = t.endOffset;
            if (c == '(' || c == '[' || c == '{') open.push_back(&t);
            else if (c == ')' || c == ']' || c == '}')
            {
                if (open.empty())
                {
                    if (c == '}')
                        fail("missing ';' after the value of keyword " + inQuotes(e.keyword) + " (found '}')",
                             t.line);
                    fail(std::string("unbalanced '") + c + "'" + ofKey, t.line);
                }
                const char o = open.back()->text[0];
                const char want = o == '(' ? ')' : o == '[' ? ']' : '}';
                if (c != want)
                    fail(std::string("mismatched '") + c + "'" + ofKey + ": expected '" + want +
                             "' to close the '" + o + "' of line " + std::to_string(open.back()->line),
                         t.line);
                open.pop_back();
            }
            e.tokens.push_back(t.token());
            continue;
        }
        valueEnd = t.endOffset;
        if (t.kind == LexToken::Kind::eval)
        {
            e.expanded = true;
            e.tokens.push_back(evaluate(d, t.text, here));
            continue;
        }
        if (t.kind == LexToken::Kind::word && t.text == "#eval")
        {
            if (s.peek().kind != LexToken::Kind::string)
                fail("#eval expects { expression } or \"expression\"" + ofKey, t.line);
            e.expanded = true;
            e.tokens.push_back(evaluate(d, s.peek().text, here));
            valueEnd = s.peek().endOffset;
            ++s.pos;
            continue;
        }
        if (t.kind == LexToken::Kind::word && t.text[0] == '#')
            fail("unknown directive '" + t.text + "'" + ofKey + " (only #eval is allowed in a value)", t.line);
        if (t.kind == LexToken::Kind::word && t.text[0] == '$')
        {
            e.expanded = true;
            const Entry& v = variable(d, t.text, here);
            if (v.isDict())
            {
                if (!e.tokens.empty() || !open.empty() || !s.peek().is(';'))
                    fail("'" + t.text + "' is a dictionary: use it alone as a value ('key " + t.text +
                             ";') or at keyword position to splice its entries",
                         t.line);
                e.dict = copyInto(*v.dict, d, e.keyword, here);
                e.where.lastLine = s.peek().line;
                e.span.valueEnd = valueEnd;
                e.span.end = s.peek().endOffset;
                ++s.pos;
                return;
            }
            charge(v.tokens.size(), here);
            for (Token tok : v.tokens)
            {
                tok.line = t.line;
                e.tokens.push_back(std::move(tok));
            }
            continue;
        }
        e.tokens.push_back(t.token());
    }
}

void DictionaryParser::directive(Dictionary& d, Source& s, int depth)
{
    const LexToken t = s.tokens[s.pos++];
    const SourceLocation here{s.file, t.line, t.lastLine};
    const LexToken& arg = s.peek();
    const bool argIsName = arg.kind == LexToken::Kind::string || arg.kind == LexToken::Kind::word;
    if (t.text == "#include" || t.text == "#includeIfPresent" || t.text == "#includeEtc")
    {
        if (!argIsName) throw FatalError("Syntax error", t.text + " expects a file name: " + t.text + " \"file\"", here);
        ++s.pos;
        include(d, s, t, arg.text, depth);
        return;
    }
    if (t.text == "#remove")
    {
        std::vector<std::string> keys;
        if (argIsName) keys.push_back(s.tokens[s.pos++].text);
        else if (arg.is('('))
        {
            for (++s.pos; !s.peek().is(')'); ++s.pos)
            {
                const LexToken& k = s.peek();
                if (k.kind != LexToken::Kind::string && k.kind != LexToken::Kind::word)
                    throw FatalError("Syntax error", "#remove ( ... ) expects keywords and a closing ')', got '" +
                                                         k.text + "'",
                                     SourceLocation{s.file, t.line, k.line});
                keys.push_back(k.text);
            }
            ++s.pos;
        }
        else throw FatalError("Syntax error", "#remove expects a keyword or a list of keywords (a b)", here);
        for (const auto& k : keys)
            for (auto it = d.entries_.begin(); it != d.entries_.end(); ++it)
                if (it->keyword == k)
                {
                    d.entries_.erase(it);
                    break;
                }
        return;
    }
    throw FatalError("Syntax error", "unknown directive '" + t.text +
                                         "'; valid: #include #includeIfPresent #includeEtc #remove, and #eval in a value",
                     here);
}

void DictionaryParser::include(Dictionary& d, const Source& s, const LexToken& t, const std::string& name,
                               int depth)
{
    namespace fs = std::filesystem;
    const SourceLocation here{s.file, t.line, t.lastLine};
    fs::path path;
    if (t.text == "#includeEtc") path = fs::path(etcDir_) / name;
    else if (!name.empty() && name[0] == '/') path = name;
    else path = fs::path(s.file).parent_path() / name;
    std::error_code ec;
    if (name.empty() || !fs::is_regular_file(path, ec))
    {
        if (t.text == "#includeIfPresent") return;
        throw FatalError("Include not found", t.text + " \"" + name + "\": cannot find a file " + inQuotes(path.string()) +
                                                  (t.text == "#includeEtc" ? " (etc directory " + inQuotes(etcDir_) + ")" : ""),
                         here);
    }
    if (includeStack_.size() >= maxIncludeDepth)
        throw FatalError("Recursive include", t.text + " \"" + name + "\": includes nested deeper than " +
                                                  std::to_string(maxIncludeDepth) + " files", here);
    const std::string canonical = fs::weakly_canonical(path, ec).string();
    for (const auto& open : includeStack_)
        if (open == canonical)
            throw FatalError("Recursive include", t.text + " \"" + name + "\" includes " + inQuotes(canonical) +
                                                      ", which is already being read", here);
    Source inc{tokenize(readDictionaryText(path.string(), here), path.string()), 0, path.string(), false};
    includeStack_.push_back(canonical);
    parseEntries(d, inc, nullptr, depth + 1);
    includeStack_.pop_back();
}

void DictionaryParser::splice(Dictionary& d, Source& s)
{
    const LexToken t = s.tokens[s.pos++];
    const SourceLocation here{s.file, t.line, t.lastLine};
    const Entry& v = variable(d, t.text, here);
    if (!v.isDict())
        throw FatalError("Syntax error", "'" + t.text + "' at keyword position splices a sub-dictionary, but " +
                                             inQuotes(v.keyword) + " is not a dictionary (or a ';' is missing before it)",
                         here);
    auto copy = copyInto(*v.dict, d, "", here);
    for (auto& e : copy->entries_)
    {
        if (e.isDict())
        {
            e.dict->parent_ = &d;
            e.dict->rescope(join(d.scope_, e.keyword));
        }
        addEntry(d, std::move(e));
    }
    if (s.peek().is(';')) ++s.pos;
}

const Entry& DictionaryParser::variable(const Dictionary& d, const std::string& reference,
                                        const SourceLocation& where) const
{
    std::string name = reference.substr(1);
    if (name.size() >= 2 && name.front() == '{' && name.back() == '}') name = name.substr(1, name.size() - 2);
    const auto undefined = [&](const std::string& why) -> const Entry& {
        throw FatalError("Undefined variable", "'" + reference + "' " + why, where);
    };
    const Dictionary* scope = &d;
    std::vector<std::string> parts;
    bool searchUp = true;
    if (!name.empty() && (name[0] == ':' || name[0] == '/'))
    {
        while (scope->parent_) scope = scope->parent_;
        parts = splitString(name.substr(1), name[0] == ':' ? '.' : '/');
        searchUp = false;
    }
    else parts = splitString(name, '/');
    std::size_t k = 0;
    for (; k < parts.size() && parts[k] == ".."; ++k)
    {
        if (!scope->parent_) return undefined("goes above the top-level dictionary");
        scope = scope->parent_;
    }
    if (k == parts.size() || parts[k].empty()) return undefined("names no keyword");
    const Entry* e = nullptr;
    for (const Dictionary* sc = scope; sc && !e; sc = searchUp ? sc->parent_ : nullptr)
        e = sc->findEntry(parts[k]);
    if (!e)
    {
        std::vector<std::string> visible;
        for (const Dictionary* sc = scope; sc; sc = searchUp ? sc->parent_ : nullptr)
            for (const auto& key : sc->keys()) visible.push_back(key);
        const std::string near = nearestWord(parts[k], visible);
        return undefined("is not defined: no keyword " + inQuotes(parts[k]) + " in " + scope->describe() +
                         (searchUp ? " or the dictionaries around it" : "") +
                         (near.empty() ? "" : "; did you mean " + inQuotes(near) + "?"));
    }
    for (++k; k < parts.size(); ++k)
    {
        if (!e->isDict()) return undefined("is not defined: " + inQuotes(e->keyword) + " is not a dictionary");
        const Dictionary& sub = *e->dict;
        e = sub.findEntry(parts[k]);
        if (!e) return undefined("is not defined: no keyword " + inQuotes(parts[k]) + " in " + sub.describe());
    }
    return *e;
}

Token DictionaryParser::evaluate(const Dictionary& d, const std::string& expression, const SourceLocation& where)
{
    const auto lookup = [&](const std::string& name) {
        const Entry& e = variable(d, "${" + name + "}", where);
        DimensionedScalar v;
        if (e.isDict() || !readScalar(e.tokens, v).empty())
            throw FatalError("Bad #eval", "#eval{" + expression + "}: $" + name + " is not a number (it is '" +
                                              (e.isDict() ? std::string("{ ... }") : tokensText(e.tokens)) + "')",
                             where);
        return v.value;
    };
    Token t;
    t.kind = Token::Kind::number;
    t.number = evaluateExpression(expression, lookup, where);
    t.text = formatNumber(t.number);
    t.line = where.firstLine;
    return t;
}

std::shared_ptr<Dictionary> DictionaryParser::copyInto(const Dictionary& source, Dictionary& parent,
                                                       const std::string& keyword, const SourceLocation& where)
{
    charge(countTokens(source), where);
    int level = 1;
    for (const Dictionary* p = &parent; p->parent_; p = p->parent_) ++level;
    if (level + nestingBelow(source) > maxNesting)
        throw FatalError("Syntax error", "copying " + source.describe() + " here would nest dictionaries deeper than " +
                                             std::to_string(maxNesting) + " levels",
                         where);
    auto copy = std::make_shared<Dictionary>(source);
    forgetText(*copy, true);
    copy->parent_ = &parent;
    copy->rescope(join(parent.scope_, keyword));
    return copy;
}

void DictionaryParser::forgetText(Dictionary& d, bool copied)
{
    d.text_ = TextSpan{};
    for (auto& e : d.entries_)
    {
        e.span = TextSpan{};
        e.expanded = e.expanded || copied;
        if (e.isDict()) forgetText(*e.dict, copied);
    }
}

int DictionaryParser::nestingBelow(const Dictionary& d)
{
    int n = 0;
    for (const auto& e : d.entries_)
        if (e.isDict()) n = std::max(n, 1 + nestingBelow(*e.dict));
    return n;
}

std::size_t DictionaryParser::countTokens(const Dictionary& d)
{
    std::size_t n = 0;
    for (const auto& e : d.entries_) n += 1 + e.tokens.size() + (e.isDict() ? countTokens(*e.dict) : 0);
    return n;
}

void DictionaryParser::charge(std::size_t tokens, const SourceLocation& where)
{
    expanded_ += tokens;
    if (expanded_ > maxExpansion)
        throw FatalError("Expansion too large", "$variables and splicing expand to more than " +
                                                    std::to_string(maxExpansion) + " tokens",
                         where);
}

void DictionaryParser::addEntry(Dictionary& d, Entry e)
{
    for (auto& old : d.entries_)
    {
        if (old.keyword != e.keyword) continue;
        if (old.isDict() && e.isDict())
        {
            if (e.dict->text_.known()) old.dict->text_ = e.dict->text_;  // new entries go in the last block
            for (auto& sub : e.dict->entries_)
            {
                if (sub.isDict()) sub.dict->parent_ = old.dict.get();
                addEntry(*old.dict, std::move(sub));
            }
        }
        else old = std::move(e);
        return;
    }
    d.entries_.push_back(std::move(e));
}
}
