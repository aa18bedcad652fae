// Turns a BlockParticlesSpec into particles (pure geometry, no files).
//
// Precedence, highest first: voids remove every particle whose centre lies in
// their box (faces included); a solid removes wall and fluid particles strictly
// inside its box; a wall removes fluid particles strictly inside its layers;
// among fluid blocks (and among walls) the earlier one keeps shared sites.
// Two overlapping solids are an error. Particles outside the domain (faces
// included in the domain) are removed and counted per body.
//
// Fields: position, velocity, density, pressure, mass = rho0 dp^3, kind,
// body, material, tag (tagClamped, tagTraction, tagProbe), id = 0..N-1 in
// generation order (bodies in order, each lattice x fastest, then y, then z),
// plus tractionStress when any traction zone exists. Fluid starts hydrostatic:
// p = rho0 |g| depth below its block's upper face (along gravity), rho from the
// inverse Tait equation; walls and solids start at rho0, p = 0. Velocities are
// zero except in a solid block with an initialVelocity (initialVelocity.H),
// whose particles take it at their positions, its clamped ones excepted.
// A probe tags the particle of its body nearest to its position (the first in
// generation order on a tie).
//
// Errors (FatalError "Bad geometry" at the offending entry's file:line): dp <= 0,
// min >= max, a block outside the domain, an unknown material or one of the
// wrong type, a fluid material without c0, a body or zone with no particles,
// overlapping solids, particles in two traction zones, a probe of an unknown body,
// a block of more than 2e9 lattice sites.
#pragma once
#include "blockParticlesSpec.H"
#include "generatedCase.H"

namespace sph
{
GeneratedCase generateParticles(const BlockParticlesSpec& spec);

// Wall layers used for a wall block: its own 'layers', else ceil(2h/dp)
int wallLayers(const WallBlockSpec& wall, double hOverDp);
}
