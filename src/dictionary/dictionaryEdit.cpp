// Editing with scoped keys "a/b/c": set, add, remove, lookupScoped.
// At the top level, "FoamFile/..." addresses the header.
#include "dictionary.H"
#include "dictionaryParser.H"

namespace sph
{
namespace
{
std::vector<std::string> scopedParts(const std::string& scopedKey, const SourceLocation& where)
{
    auto parts = splitString(scopedKey, '/');
    for (const auto& p : parts)
        if (p.empty())
            throw FatalError("Bad keyword", "bad scoped keyword '" + scopedKey + "' (expected names separated by '/')",
                             where);
    return parts;
}
}

Dictionary* Dictionary::descend(const std::string& scopedKey, std::string& leaf, bool create)
{
    const auto parts = scopedParts(scopedKey, where_);
    Dictionary* d = this;
    for (std::size_t k = 0; k + 1 < parts.size(); ++k)
    {
        const std::string& name = parts[k];
        if (k == 0 && name == "FoamFile" && !parent_ && scope_.empty())
        {
            if (!header_)
            {
                if (!create) return nullptr;
                header_ = std::make_shared<Dictionary>();
                header_->scope_ = "FoamFile";
                header_->file_ = file_;
            }
            d = header_.get();
            continue;
        }
        Entry* e = nullptr;
        for (auto& candidate : d->entries_)
            if (candidate.keyword == name) e = &candidate;
        if (!e)
        {
            if (!create) return nullptr;
            Entry sub;
            sub.keyword = name;
            sub.where = SourceLocation{d->file_, 0, 0};
            sub.dict = std::make_shared<Dictionary>();
            sub.dict->scope_ = d->scope_.empty() ? name : d->scope_ + "/" + name;
            sub.dict->file_ = d->file_;
            sub.dict->parent_ = d;
            d->entries_.push_back(std::move(sub));
            e = &d->entries_.back();
        }
        else if (!e->isDict())
            throw FatalError("Bad keyword", "'" + scopedKey + "': '" + name + "' in " + d->describe() +
                                                " is not a dictionary",
                             e->where);
        d = e->dict.get();
    }
    leaf = parts.back();
    return d;
}

void Dictionary::set(const std::string& scopedKey, const std::string& valueText)
{
    std::string leaf;
    Dictionary* d = descend(scopedKey, leaf, true);
    Entry e = DictionaryParser("").parseValue(*d, leaf, valueText);
    e.where = SourceLocation{d->file_, 0, 0};
    for (auto& old : d->entries_)
        if (old.keyword == leaf)
        {
            old = std::move(e);
            return;
        }
    d->entries_.push_back(std::move(e));
}

void Dictionary::add(const std::string& scopedKey, const std::string& valueText)
{
    std::string leaf;
    Dictionary* d = descend(scopedKey, leaf, true);
    if (const Entry* old = d->findEntry(leaf))
        throw FatalError("Entry exists", "keyword '" + leaf + "' already exists in " + d->describe() +
                                             " (use set to replace it)",
                         old->where);
    set(scopedKey, valueText);
}

void Dictionary::remove(const std::string& scopedKey)
{
    std::string leaf;
    Dictionary* d = descend(scopedKey, leaf, false);
    if (d)
        for (auto it = d->entries_.begin(); it != d->entries_.end(); ++it)
            if (it->keyword == leaf)
            {
                d->entries_.erase(it);
                return;
            }
    throw FatalError("Missing keyword", "cannot remove '" + scopedKey + "': no such entry in " + describe(), where_);
}

const Entry* Dictionary::lookupScoped(const std::string& scopedKey) const
{
    const auto parts = scopedParts(scopedKey, where_);
    const Dictionary* d = this;
    for (std::size_t k = 0; k + 1 < parts.size(); ++k)
    {
        if (k == 0 && parts[0] == "FoamFile" && !parent_ && scope_.empty() && header_)
        {
            d = header_.get();
            continue;
        }
        const Entry* e = d->findEntry(parts[k]);
        if (!e || !e->isDict()) return nullptr;
        d = e->dict.get();
    }
    return d->findEntry(parts.back());
}
}
