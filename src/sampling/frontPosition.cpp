#include "frontPosition.H"
#include "sphCore/fatalError.H"
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace sph
{
namespace
{
std::int64_t cellOf(double v, double size) { return std::int64_t(std::floor(v / size)); }

std::uint64_t cellKey(std::int64_t i, std::int64_t j, std::int64_t k)
{
    const auto m = [](std::int64_t v) { return std::uint64_t(v + (1 << 20)) & 0x1fffff; };
    return (m(i) << 42) | (m(j) << 21) | m(k);
}
}

FrontResult frontPosition(const std::vector<double>& x, const std::vector<double>& y,
                          const std::vector<double>& z, const FrontRule& rule)
{
    if (!(rule.radius > 0) || rule.minNeighbours < 0 || rule.axis < 0 || rule.axis > 2)
        throw FatalError("Bad front rule", "the front needs radius > 0, minNeighbours >= 0 and axis 0..2");
    const std::size_t n = x.size();
    const std::vector<double>* c[3] = {&x, &y, &z};
    const std::vector<double>& along = *c[rule.axis];

    std::unordered_map<std::uint64_t, std::vector<std::size_t>> grid;
    for (std::size_t i = 0; i < n; ++i)
        grid[cellKey(cellOf(x[i], rule.radius), cellOf(y[i], rule.radius), cellOf(z[i], rule.radius))].push_back(i);

    const auto neighbours = [&](std::size_t i) {
        const std::int64_t ci = cellOf(x[i], rule.radius), cj = cellOf(y[i], rule.radius), ck = cellOf(z[i], rule.radius);
        const double r2 = rule.radius * rule.radius;
        int count = 0;
        for (int a = -1; a <= 1; ++a)
            for (int b = -1; b <= 1; ++b)
                for (int d = -1; d <= 1; ++d)
                {
                    const auto cell = grid.find(cellKey(ci + a, cj + b, ck + d));
                    if (cell == grid.end()) continue;
                    for (std::size_t j : cell->second)
                    {
                        if (j == i) continue;
                        const double dx = x[j] - x[i], dy = y[j] - y[i], dz = z[j] - z[i];
                        if (dx * dx + dy * dy + dz * dz <= r2 && ++count >= rule.minNeighbours) return count;
                    }
                }
        return count;
    };

    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return rule.maximum ? along[a] > along[b] : along[a] < along[b];
    });
    FrontResult r;
    r.position = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t k = 0; k < n; ++k)
    {
        if (neighbours(order[k]) < rule.minNeighbours) continue;
        r.found = true;
        r.position = along[order[k]];
        for (std::size_t m = 0; m < k; ++m)
            if (along[order[m]] != r.position) ++r.beyond;
        break;
    }
    if (!r.found) r.beyond = n;
    return r;
}
}
