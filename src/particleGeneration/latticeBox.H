// Axis-aligned boxes and the simple-cubic particle lattice of blockParticles.
//
// Lattice rule: a box [min, max] is filled with particles at
//   min + (i + 1/2) dp,  i = 0 .. n-1,  n = round((max - min)/dp)  per axis,
// so every particle stands dp/2 inside the faces and two boxes sharing a face
// give one continuous lattice across it. When (max - min)/dp is not a whole
// number the lattice still starts at min + dp/2 (see latticeIsExact).
//
// Two membership tests, both with a tolerance of 1e-6 dp:
//  - containsOpen: strictly inside (block regions used for precedence);
//  - containsClosed: inside or on a face (selection boxes: voids, zones, domain).
#pragma once
#include "sphCore/vec3.H"
#include <array>
#include <cmath>
#include <vector>

namespace sph
{
using Point = Vec3T<double>;

struct Box
{
    Point min, max;

    bool containsOpen(const Point& p, double tol) const
    {
        for (int k = 0; k < 3; ++k)
            if (!(p[k] > min[k] + tol && p[k] < max[k] - tol)) return false;
        return true;
    }
    bool containsClosed(const Point& p, double tol) const
    {
        for (int k = 0; k < 3; ++k)
            if (!(p[k] >= min[k] - tol && p[k] <= max[k] + tol)) return false;
        return true;
    }
    // min < max in every component
    bool isValid() const { return min.x < max.x && min.y < max.y && min.z < max.z; }
    // the open boxes share a volume thicker than tol in every direction
    bool overlaps(const Box& o, double tol) const
    {
        for (int k = 0; k < 3; ++k)
            if (std::fmin(max[k], o.max[k]) - std::fmax(min[k], o.min[k]) <= tol) return false;
        return true;
    }
};

// Number of lattice spacings along axis k: round((max - min)/dp)
inline long latticeCount(const Box& b, double dp, int k)
{
    return std::lround((b.max[k] - b.min[k]) / dp);
}

// (max - min)/dp is a whole number (to 1e-6) along every axis
inline bool latticeIsExact(const Box& b, double dp)
{
    for (int k = 0; k < 3; ++k)
    {
        const double n = (b.max[k] - b.min[k]) / dp;
        if (std::fabs(n - std::round(n)) > 1e-6) return false;
    }
    return true;
}

// Lattice sites of the box, x fastest, then y, then z.
inline std::vector<Point> latticeSites(const Box& b, double dp)
{
    const long nx = latticeCount(b, dp, 0), ny = latticeCount(b, dp, 1), nz = latticeCount(b, dp, 2);
    std::vector<Point> sites;
    if (nx <= 0 || ny <= 0 || nz <= 0) return sites;
    sites.reserve(std::size_t(nx) * ny * nz);
    for (long k = 0; k < nz; ++k)
        for (long j = 0; j < ny; ++j)
            for (long i = 0; i < nx; ++i)
                sites.emplace_back(b.min.x + (i + 0.5) * dp, b.min.y + (j + 0.5) * dp,
                                   b.min.z + (k + 0.5) * dp);
    return sites;
}
}
