#include "dictionaryEditCheck.H"

namespace sph
{
namespace
{
std::string listed(const std::vector<std::string>& keys)
{
    std::string out;
    for (const auto& k : keys) out += (out.empty() ? "" : " ") + k;
    return "(" + out + ")";
}

struct Comparison
{
    const std::string& editedKey;
    const std::string& path;
    std::vector<std::string> changed;

    [[noreturn]] void fail(const std::string& why) const
    {
        throw FatalError("Edit check failed", "editing '" + editedKey + "' in " + path + ": " + why +
                                                  "; the file is left unchanged",
                         SourceLocation{path, 0, 0});
    }

    void compare(const Dictionary& want, const Dictionary& got, const std::string& scope)
    {
        const std::string where = scope.empty() ? "the top level" : "'" + scope + "'";
        if (want.keys() != got.keys())
            fail("the edited file would give " + where + " the keywords " + listed(got.keys()) + ", not " +
                 listed(want.keys()));
        for (std::size_t k = 0; k < want.entries().size(); ++k)
        {
            const Entry& w = want.entries()[k];
            const Entry& g = got.entries()[k];
            const std::string key = scope.empty() ? w.keyword : scope + "/" + w.keyword;
            const std::string wantText = Dictionary::valueText(w), gotText = Dictionary::valueText(g);
            if (key == editedKey)
            {
                if (wantText != gotText)
                    fail("the edited file would read '" + key + "' as '" + gotText + "', not '" + wantText + "'");
                continue;
            }
            if (w.isDict() && g.isDict()) compare(*w.dict, *g.dict, key);
            else if (w.isDict() == g.isDict() && wantText == gotText) continue;
            else if (!w.isDict() && !g.isDict() && g.expanded) changed.push_back(key);
            else fail("the edited file would change '" + key + "' from '" + wantText + "' to '" + gotText + "'");
        }
    }
};
}

std::vector<std::string> checkEdit(const Dictionary& expected, const Dictionary& actual,
                                   const std::string& editedKey, const std::string& path)
{
    Comparison c{editedKey, path, {}};
    if ((expected.header() == nullptr) != (actual.header() == nullptr))
        c.fail("the edited file would " + std::string(expected.header() ? "lose" : "gain") + " its FoamFile header");
    if (expected.header()) c.compare(*expected.header(), *actual.header(), "FoamFile");
    c.compare(expected, actual, "");
    return c.changed;
}
}
