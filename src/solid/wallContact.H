// Contact of solid particles with rigid walls. Not in the paper, whose
// framework has no solid-wall interaction: without it a fragment that
// reaches the floor passes through it and leaves the domain. It is a
// unilateral constraint, not a contact force, so there is no stiffness or
// penalty to calibrate:
//
//   a solid particle a closer than dp (the spacing at which blockParticles
//   places solid particles beside wall particles) to its nearest wall
//   particle is in contact, with the wall's outward normal n; in contact,
//   neither its velocity nor its acceleration may point into the wall:
//   u <- u - min(u . n, 0) n for u = v_a at the start of the step and for
//   a_a of every evaluation of the rates.
//
// With both constrained, the predictor-corrector (Algorithm 1) moves the
// particle only along or away from the wall within the step. The particle
// does not bounce and slides without friction; a deformable body still
// rebounds as its own elastic energy pushes it off the wall. n is the
// direction of sum_w (x_a - x_w) W(|x_a - x_w|) over the wall particles
// within the kernel's support: the normal of a flat wall, the bisector at an
// edge or a corner. Walls are at rest.
#pragma once
#include "sphCore/hostDevice.H"
#include "sphCore/vec3.H"

namespace sph
{
struct WallNoPenetration
{
    real minDistance;  // dp

    // n of a particle in contact, the zero vector otherwise; awayFromWall =
    // sum_w (x_a - x_w) W_aw, nearest = the distance to the nearest wall particle
    SPH_HD Vec3 contactNormal(const Vec3& awayFromWall, real nearest) const
    {
        const real length = norm(awayFromWall);
        if (!(nearest < minDistance) || !(length > 0)) return Vec3();
        return awayFromWall * (real(1) / length);
    }

    // u without its component into the wall (n = 0: no contact, u unchanged)
    SPH_HD static Vec3 constrain(const Vec3& u, const Vec3& n)
    {
        const real un = dot(u, n);
        return un < 0 ? u - n * un : u;
    }
};
}
