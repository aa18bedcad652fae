// Fracture states of a solid lattice for the crack surface and path tests:
// an nx x ny x nz block of spacing dp = 0.01 (body 1, "gate" of
// syntheticMetadata) with the fields of fragments.H, the pseudo-springs
// found here by brute force (partners within 1.8 dp, by slot), not with the
// network builder the analysis uses, so that the mask bits are set
// independently of it.
#pragma once
#include "syntheticCase.H"
#include "sphCore/particleFields.H"
#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace sph::test
{
inline constexpr double crackDp = 0.01;

struct CrackLattice
{
    int nx = 0, ny = 0, nz = 0;
    std::vector<Particle> solid;                     // slot s = index in solid
    std::vector<std::vector<std::size_t>> partners;  // per slot, by slot, within 1.8 dp

    // lattice coordinates (i, j, k) of slot s
    std::array<int, 3> cell(std::size_t s) const;
};

// periodicX: the springs of a block that spans the period nx dp along x, as
// the solver joins it across the periodic face
CrackLattice crackLattice(int nx, int ny, int nz, bool periodicX = false);

// spring (s, t) broken? (called with s < t); which end marks it is chosen here
using BrokenRule = std::function<bool(const CrackLattice&, std::size_t s, std::size_t t)>;

// The state: two fluid particles first, then the solid ones in reverse slot
// order (the solver re-sorts particles); each broken spring marked at one
// end only (the lower slot for even s + t, else the higher). With
// displacement, a "displacement" field u(slot) is added.
ParticleFields crackState(const CrackLattice& l, const BrokenRule& broken,
                          const std::function<std::array<double, 3>(std::size_t)>& displacement = {});
}
