#include "dictionary.H"
#include <algorithm>
#include <cctype>

namespace sph
{
namespace
{
std::string lower(const std::string& s)
{
    std::string l = s;
    for (char& c : l) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return l;
}

// Optimal string alignment distance: insertions, deletions, substitutions and
// transpositions of neighbours each cost 1.
std::size_t editDistance(const std::string& a, const std::string& b)
{
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
    for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= n; ++i)
        for (std::size_t j = 1; j <= m; ++j)
        {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[n][m];
}
}

std::string nearestWord(const std::string& word, const std::vector<std::string>& candidates)
{
    const std::string w = lower(word);
    std::string best;
    std::size_t bestDistance = 0;
    for (const auto& c : candidates)
    {
        if (c.size() > 256 || w.size() > 256) continue;  // no suggestions among huge names
        const std::size_t d = editDistance(w, lower(c));
        // close: at most a third of the longer word wrong (at least one edit allowed),
        // and not a complete replacement
        const std::size_t allowed = std::max<std::size_t>(1, std::max(w.size(), c.size()) / 3);
        if (d > allowed || d >= std::max(w.size(), c.size())) continue;
        if (best.empty() || d < bestDistance)
        {
            best = c;
            bestDistance = d;
        }
    }
    return best;
}
}
