// The front of a phase along an axis, robust to detached droplets.
//
// Rule: the front is the largest (side max) or smallest (side min) coordinate
// along the axis of a particle that has at least minNeighbours OTHER particles
// of the same set within a distance <= radius (default radius 2 dp,
// minNeighbours 4). A detached droplet or spray of at most minNeighbours
// particles, farther than radius from the bulk, therefore never sets the
// front; particles beyond the front are counted and reported.
//
// Cost: a hash grid of cell size radius, candidates visited from the extreme
// inwards until one qualifies: O(N log N) for N particles.
#pragma once
#include <cstddef>
#include <vector>

namespace sph
{
struct FrontRule
{
    int axis = 0;            // 0 x, 1 y, 2 z
    bool maximum = true;     // side max (else min)
    double radius = 0;       // > 0
    int minNeighbours = 4;   // >= 0 (0: the plain extreme)
};

struct FrontResult
{
    bool found = false;      // false: no particle qualifies (then position is NaN)
    double position = 0;
    std::size_t beyond = 0;  // particles of the set beyond the front (ignored droplets)
};

// x, y, z: coordinates of the particles of the phase (same length)
FrontResult frontPosition(const std::vector<double>& x, const std::vector<double>& y,
                          const std::vector<double>& z, const FrontRule& rule);
}
