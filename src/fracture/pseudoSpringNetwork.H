// Pseudo-spring network of the solid (paper section 3.3), built once from the
// reference configuration on the host and kept as CSR arrays: the springs of
// particle i are s in [offsets[i], offsets[i+1]), to partner[s], with rest
// length restLength[s] and interaction level state[s] (f_ij: 1 intact,
// 0 broken). Every spring is stored twice (i->j and j->i) with identical rest
// lengths. The springs are also the neighbour set of the solid's corrected
// gradient and conservation sums (eqs. 20-22).
//
// Spring radius. The paper connects i to "particles that can connect to i
// directly without intersecting others". On the simple-cubic lattice of
// spacing dp, with particles as spheres of diameter dp, these are exactly the
// 26 particles of the 3x3x3 block around i: the shells at dp, sqrt(2) dp and
// sqrt(3) dp (the line to (1,1,1) dp passes 0.82 dp from the nearest other
// particle), while the next shell at 2 dp lies behind the first and (2,1,0) dp
// passes 0.45 dp < dp/2 from (1,0,0) dp. The default radius 1.8 dp lies between
// sqrt(3) dp = 1.73 dp and 2 dp with a margin for slightly irregular particle
// sets. 26 partners in all directions keep A_i (eq. 20) invertible up to edges
// and corners of a body and give cracks more directions than the first shell.
// The radius must stay inside the kernel support 2h (h/dp > 0.9 for 1.8 dp).
//
// Building uses a cell grid of cell size = radius (particles sorted by cell
// key, 27 cells searched per particle): O(N log N), never O(N^2).
#pragma once
#include "sphCore/fatalError.H"
#include "sphCore/hostDevice.H"
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sph
{
inline constexpr double defaultSpringRadiusFactor = 1.8;  // spring radius / dp, see above

struct PseudoSpringNetwork
{
    std::vector<std::int32_t> offsets;  // n + 1
    std::vector<std::int32_t> partner;  // particle index of the other end
    std::vector<real> restLength;       // r0_ij = |X_i - X_j| in the reference configuration
    std::vector<std::uint8_t> state;    // f_ij

    std::size_t particleCount() const { return offsets.empty() ? 0 : offsets.size() - 1; }
    std::size_t springCount() const { return partner.size(); }
};

// x, y, z: reference coordinates of n particles (component arrays);
// group: per particle, springs join only particles of the same group >= 0
// (pass the body index, -1 for fluid and walls); nullptr joins all particles.
// Partners of each particle are sorted by index.
inline PseudoSpringNetwork buildPseudoSpringNetwork(std::size_t n, const real* x, const real* y, const real* z,
                                                    const std::int32_t* group, double radius)
{
    if (!(radius > 0))
        throw FatalError("Bad pseudo-spring radius", "the spring radius must be > 0, got " + std::to_string(radius));
    if (n >= std::size_t(INT32_MAX))
        throw FatalError("Too many particles", "the pseudo-spring network indexes particles with int32");
    auto inGroup = [&](std::size_t i) { return group == nullptr || group[i] >= 0; };

    double lo[3] = {0, 0, 0};
    bool any = false;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!inGroup(i)) continue;
        const double p[3] = {x[i], y[i], z[i]};
        for (int k = 0; k < 3; ++k) lo[k] = any ? std::min(lo[k], p[k]) : p[k];
        any = true;
    }
    constexpr std::int64_t maxCells = std::int64_t(1) << 20;  // per axis; 3 x 21 bits per key
    auto cellCoord = [&](double v, int k) {
        const double c = std::floor((v - lo[k]) / radius);
        if (!(c < double(maxCells - 1)))
            throw FatalError("Solid too large for the spring grid",
                             "the solid spans more than 2^20 spring radii along axis " + std::to_string(k));
        return std::int64_t(c);
    };
    auto key = [](std::int64_t cx, std::int64_t cy, std::int64_t cz) { return (cx << 42) | (cy << 21) | cz; };

    std::vector<std::pair<std::int64_t, std::int32_t>> cells;  // (cell key, particle), sorted
    std::vector<std::int64_t> cellOf(n, -1);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!inGroup(i)) continue;
        cellOf[i] = key(cellCoord(x[i], 0), cellCoord(y[i], 1), cellCoord(z[i], 2));
        cells.emplace_back(cellOf[i], std::int32_t(i));
    }
    std::sort(cells.begin(), cells.end());

    PseudoSpringNetwork net;
    net.offsets.assign(n + 1, 0);
    const real r2max = real(radius * radius);
    std::vector<std::int32_t> mine;
    for (std::size_t i = 0; i < n; ++i)
    {
        mine.clear();
        if (inGroup(i))
        {
            const std::int64_t c = cellOf[i];
            const std::int64_t cx = c >> 42, cy = (c >> 21) & (maxCells * 2 - 1), cz = c & (maxCells * 2 - 1);
            for (std::int64_t dx = -1; dx <= 1; ++dx)
                for (std::int64_t dy = -1; dy <= 1; ++dy)
                    for (std::int64_t dz = -1; dz <= 1; ++dz)
                    {
                        if (cx + dx < 0 || cy + dy < 0 || cz + dz < 0) continue;
                        const std::int64_t k = key(cx + dx, cy + dy, cz + dz);
                        auto it = std::lower_bound(cells.begin(), cells.end(), std::make_pair(k, std::int32_t(-1)));
                        for (; it != cells.end() && it->first == k; ++it)
                        {
                            const std::size_t j = std::size_t(it->second);
                            if (j == i || (group && group[j] != group[i])) continue;
                            const real ex = x[i] - x[j], ey = y[i] - y[j], ez = z[i] - z[j];
                            if (ex * ex + ey * ey + ez * ez <= r2max) mine.push_back(std::int32_t(j));
                        }
                    }
            std::sort(mine.begin(), mine.end());
        }
        for (std::int32_t j : mine)
        {
            const real ex = x[i] - x[j], ey = y[i] - y[j], ez = z[i] - z[j];
            net.partner.push_back(j);
            net.restLength.push_back(std::sqrt(ex * ex + ey * ey + ez * ez));
        }
        if (net.partner.size() >= std::size_t(INT32_MAX))
            throw FatalError("Too many pseudo-springs", "more than 2^31 springs; the CSR offsets are int32");
        net.offsets[i + 1] = std::int32_t(net.partner.size());
    }
    net.state.assign(net.partner.size(), std::uint8_t(1));
    return net;
}

// The network after the particles were permuted: new particle k is old
// particle order[k] (the convention of the neighbour grid's reorder). Springs
// keep their rest lengths and states; partners of each particle are sorted.
inline PseudoSpringNetwork reorderedPseudoSpringNetwork(const PseudoSpringNetwork& old,
                                                        const std::vector<std::uint32_t>& order)
{
    const std::size_t n = old.particleCount();
    if (order.size() != n)
        throw FatalError("Bad particle order", "the permutation has " + std::to_string(order.size()) +
                                                   " entries, the spring network " + std::to_string(n) + " particles");
    std::vector<std::int32_t> newIndex(n, -1);
    for (std::size_t k = 0; k < n; ++k)
    {
        if (order[k] >= n || newIndex[order[k]] != -1)
            throw FatalError("Bad particle order", "entry " + std::to_string(k) + " is not part of a permutation");
        newIndex[order[k]] = std::int32_t(k);
    }
    PseudoSpringNetwork net;
    net.offsets.assign(n + 1, 0);
    std::vector<std::pair<std::int32_t, std::int32_t>> mine;  // (new partner, old spring)
    for (std::size_t k = 0; k < n; ++k)
    {
        const std::uint32_t i = order[k];
        mine.clear();
        for (std::int32_t s = old.offsets[i]; s < old.offsets[i + 1]; ++s) mine.emplace_back(newIndex[old.partner[s]], s);
        std::sort(mine.begin(), mine.end());
        for (const auto& [j, s] : mine)
        {
            net.partner.push_back(j);
            net.restLength.push_back(old.restLength[s]);
            net.state.push_back(old.state[s]);
        }
        net.offsets[k + 1] = std::int32_t(net.partner.size());
    }
    return net;
}
}
