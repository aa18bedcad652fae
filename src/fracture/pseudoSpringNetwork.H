// Pseudo-spring network of the solid (paper section 3.3), built once from the
// reference configuration on the host and kept as CSR arrays: the springs of
// particle i are s in [offsets[i], offsets[i+1]), to partner[s]. Every spring
// is stored twice (i->j and j->i). The springs are also the neighbour set of
// the solid's corrected gradient and conservation sums (eqs. 20-22).
// Interaction levels f_ij live with the particles, as a bit mask of broken
// springs per particle (bit k: the k-th spring of its range), so a particle has
// at most maxSpringsPerParticle springs; rest lengths are |X_i - X_j| of the
// reference positions, recomputed where needed (fracture/breakSprings.H).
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
//
// Periodic axes (the case's domain/periodic): a spring joins the nearest
// periodic images (sphCore/minimumImage.H), so a body that spans the period
// is joined across the seam as if it went on. Along such an axis the
// coordinates are wrapped into one period, cut into whole cells of edge >=
// radius that wrap around; the period must exceed twice the radius, so a
// pair has one image within it.
#pragma once
#include "sphCore/fatalError.H"
#include "sphCore/hostDevice.H"
#include "sphCore/minimumImage.H"
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sph
{
inline constexpr double defaultSpringRadiusFactor = 1.8;  // spring radius / dp, see above
inline constexpr int maxSpringsPerParticle = 32;          // bits of the int32 broken-spring mask

struct PseudoSpringNetwork
{
    std::vector<std::int32_t> offsets;  // n + 1
    std::vector<std::int32_t> partner;  // particle index of the other end

    std::size_t particleCount() const { return offsets.empty() ? 0 : offsets.size() - 1; }
    std::size_t springCount() const { return partner.size(); }
};

// x, y, z: reference coordinates of n particles (component arrays);
// group: per particle, springs join only particles of the same group >= 0
// (pass the body index, -1 for fluid and walls); nullptr joins all particles;
// image: the periods of the periodic axes (none by default).
// Partners of each particle are sorted by index.
inline PseudoSpringNetwork buildPseudoSpringNetwork(std::size_t n, const real* x, const real* y, const real* z,
                                                    const std::int32_t* group, double radius,
                                                    const MinimumImage& image = {})
{
    if (!(radius > 0))
        throw FatalError("Bad pseudo-spring radius", "the spring radius must be > 0, got " + std::to_string(radius));
    for (int k = 0; k < 3; ++k)
        if (image.period[k] > 0 && !(double(image.period[k]) > 2 * radius))
            throw FatalError("Period too short for the pseudo-springs",
                             std::string("the period along ") + "xyz"[k] + ", " + std::to_string(image.period[k]) +
                                 " m, must exceed twice the spring radius, " + std::to_string(2 * radius) + " m");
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
    std::int64_t wrapCells[3] = {0, 0, 0};  // cells over the period of a periodic axis
    for (int k = 0; k < 3; ++k)
        if (image.period[k] > 0) wrapCells[k] = std::int64_t(std::floor(double(image.period[k]) / radius));
    auto cellCoord = [&](double v, int k) {
        if (wrapCells[k] > 0)
        {
            const double P = double(image.period[k]), t = (v - lo[k]) / P - std::floor((v - lo[k]) / P);
            return std::min(std::int64_t(t * double(wrapCells[k])), wrapCells[k] - 1);
        }
        const double c = std::floor((v - lo[k]) / radius);
        if (!(c < double(maxCells - 1)))
            throw FatalError("Solid too large for the spring grid",
                             "the solid spans more than 2^20 spring radii along axis " + std::to_string(k));
        return std::int64_t(c);
    };
    // the distinct cells next to cell c along axis k (wrapped on a periodic axis)
    auto nextCells = [&](std::int64_t c, int k, std::int64_t out[3]) {
        int count = 0;
        for (std::int64_t d = -1; d <= 1; ++d)
        {
            std::int64_t v = c + d;
            if (wrapCells[k] > 0) v = (v + wrapCells[k]) % wrapCells[k];
            else if (v < 0) continue;
            bool seen = false;
            for (int m = 0; m < count; ++m) seen = seen || out[m] == v;
            if (!seen) out[count++] = v;
        }
        return count;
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
            std::int64_t near[3][3];
            const int count[3] = {nextCells(c >> 42, 0, near[0]), nextCells((c >> 21) & (maxCells * 2 - 1), 1, near[1]),
                                  nextCells(c & (maxCells * 2 - 1), 2, near[2])};
            for (int a = 0; a < count[0]; ++a)
                for (int b = 0; b < count[1]; ++b)
                    for (int d = 0; d < count[2]; ++d)
                    {
                        const std::int64_t k = key(near[0][a], near[1][b], near[2][d]);
                        auto it = std::lower_bound(cells.begin(), cells.end(), std::make_pair(k, std::int32_t(-1)));
                        for (; it != cells.end() && it->first == k; ++it)
                        {
                            const std::size_t j = std::size_t(it->second);
                            if (j == i || (group && group[j] != group[i])) continue;
                            const Vec3 e = image(Vec3(x[i] - x[j], y[i] - y[j], z[i] - z[j]));
                            if (e.x * e.x + e.y * e.y + e.z * e.z <= r2max) mine.push_back(std::int32_t(j));
                        }
                    }
            std::sort(mine.begin(), mine.end());
        }
        if (mine.size() > std::size_t(maxSpringsPerParticle))
            throw FatalError("Too many pseudo-springs",
                             "particle " + std::to_string(i) + " has " + std::to_string(mine.size()) +
                                 " partners within the spring radius " + std::to_string(radius) + " m; at most " +
                                 std::to_string(maxSpringsPerParticle) + " are supported (reduce springRadius)");
        net.partner.insert(net.partner.end(), mine.begin(), mine.end());
        if (net.partner.size() >= std::size_t(INT32_MAX))
            throw FatalError("Too many pseudo-springs", "more than 2^31 springs; the CSR offsets are int32");
        net.offsets[i + 1] = std::int32_t(net.partner.size());
    }
    return net;
}
}
