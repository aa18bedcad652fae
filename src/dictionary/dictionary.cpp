#include "dictionary.H"
#include "dictionaryParser.H"
#include <algorithm>

namespace sph
{
Dictionary::Dictionary(const Dictionary& other)
    : scope_(other.scope_), file_(other.file_), where_(other.where_), text_(other.text_), entries_(other.entries_)
{
    for (auto& e : entries_)
        if (e.dict) e.dict = std::make_shared<Dictionary>(*e.dict);
    if (other.header_) header_ = std::make_shared<Dictionary>(*other.header_);
    adoptChildren();
}

Dictionary::Dictionary(Dictionary&& other) noexcept
    : scope_(std::move(other.scope_)), file_(std::move(other.file_)), where_(std::move(other.where_)),
      text_(other.text_), entries_(std::move(other.entries_)), parent_(other.parent_), header_(std::move(other.header_))
{
    adoptChildren();
}

Dictionary& Dictionary::operator=(const Dictionary& other)
{
    if (this != &other) *this = Dictionary(other);
    return *this;
}

// Assignment replaces the content; the dictionary keeps its place (parent) in its tree.
Dictionary& Dictionary::operator=(Dictionary&& other) noexcept
{
    if (this != &other)
    {
        scope_ = std::move(other.scope_);
        file_ = std::move(other.file_);
        where_ = std::move(other.where_);
        text_ = other.text_;
        entries_ = std::move(other.entries_);
        header_ = std::move(other.header_);
        adoptChildren();
    }
    return *this;
}

void Dictionary::adoptChildren()
{
    for (auto& e : entries_)
        if (e.dict) e.dict->parent_ = this;
}

void Dictionary::rescope(const std::string& scope)
{
    scope_ = scope;
    for (auto& e : entries_)
        if (e.dict) e.dict->rescope(scope.empty() ? e.keyword : scope + "/" + e.keyword);
}

Dictionary Dictionary::readFile(const std::string& path, const std::string& etcDir)
{
    Dictionary d;
    const std::string text = readDictionaryText(path, SourceLocation{path, 0, 0});
    DictionaryParser(etcDir).parseMain(d, text, path);
    return d;
}

Dictionary Dictionary::parseString(const std::string& text, const std::string& name, const std::string& etcDir)
{
    Dictionary d;
    DictionaryParser(etcDir).parseMain(d, text, name);
    return d;
}

std::string Dictionary::describe() const
{
    return (scope_.empty() ? std::string("top-level dictionary") : "dictionary '" + scope_ + "'") + " of " +
           (file_.empty() ? std::string("<unnamed>") : file_);
}

bool Dictionary::found(const std::string& key) const { return findEntry(key) != nullptr; }

bool Dictionary::isDict(const std::string& key) const
{
    const Entry* e = findEntry(key);
    return e && e->isDict();
}

const Entry* Dictionary::findEntry(const std::string& key) const
{
    for (const auto& e : entries_)
        if (e.keyword == key) return &e;
    return nullptr;
}

const Entry& Dictionary::entry(const std::string& key) const
{
    if (const Entry* e = findEntry(key)) return *e;
    const std::string near = nearestWord(key, keys());
    throw FatalError("Missing keyword", "keyword '" + key + "' is missing in " + describe() +
                                            (near.empty() ? "" : "; did you mean '" + near + "'?"),
                     where_);
}

std::vector<std::string> Dictionary::keys() const
{
    std::vector<std::string> k;
    k.reserve(entries_.size());
    for (const auto& e : entries_) k.push_back(e.keyword);
    return k;
}

const Dictionary& Dictionary::subDict(const std::string& key) const
{
    const Entry& e = entry(key);
    if (!e.isDict()) fail(key, "expected a sub-dictionary { ... }, got '" + valueText(e) + "'");
    return *e.dict;
}

Dictionary* Dictionary::subDictPtr(const std::string& key)
{
    const Entry* e = findEntry(key);
    return e && e->isDict() ? e->dict.get() : nullptr;
}

void Dictionary::fail(const std::string& key, const std::string& message) const
{
    const Entry* e = findEntry(key);
    throw FatalError("Bad entry", "keyword '" + key + "' in " + describe() + ": " + message,
                     e ? e->where : where_);
}

void Dictionary::checkKeywords(const std::vector<std::string>& allowed) const
{
    for (const auto& e : entries_)
    {
        if (e.keyword == "FoamFile" || std::find(allowed.begin(), allowed.end(), e.keyword) != allowed.end())
            continue;
        std::vector<std::string> sorted = allowed;
        std::sort(sorted.begin(), sorted.end());
        std::string list;
        for (const auto& a : sorted) list += (list.empty() ? "" : " ") + a;
        const std::string near = nearestWord(e.keyword, allowed);
        throw FatalError("Unknown keyword", "Unknown keyword '" + e.keyword + "' in " + describe() +
                                                (near.empty() ? "" : "; did you mean '" + near + "'?") +
                                                "\n    Valid keywords: " + list,
                         e.where);
    }
}
}
