// The solid-wall contact (solid/wallContact.H) over the solid particles
// (sphSchemes solid { wallContact { type noPenetration; } }; SphEngine).
// Entry k of the list is solid particle list[k]; the contact normals are
// list-indexed (3 x count, component-major), zero for a particle out of
// contact and for clamped particles, which are held.
//   FindWallContacts       after the sort, before the step's start state is
//                          saved: the normals, and the start velocities
//                          constrained
//   ConstrainAcceleration  after every evaluation of the solid's rates (also
//                          the structure acceleration of eq. 9 in coupled scenes)
#pragma once
#include "solid/wallContact.H"
#include "sphCore/neighbourGrid.H"
#include "sphCore/particleFields.H"
#include "sphCore/particleKind.H"
#include "sphCore/wendlandKernel.H"

namespace sph
{
struct ContactNormals
{
    real* c;
    std::size_t count;
    SPH_HD Vec3 load(std::size_t k) const { return Vec3(c[k], c[count + k], c[2 * count + k]); }
    SPH_HD void store(std::size_t k, const Vec3& n) const
    {
        c[k] = n.x;
        c[count + k] = n.y;
        c[2 * count + k] = n.z;
    }
};

// u_a <- constrain(u_a, n_k) of the component-major vector (ux, uy, uz)
SPH_HD SPH_INLINE void constrainVector(real* ux, real* uy, real* uz, std::size_t a, const Vec3& n)
{
    const Vec3 u = WallNoPenetration::constrain(Vec3(ux[a], uy[a], uz[a]), n);
    ux[a] = u.x;
    uy[a] = u.y;
    uz[a] = u.z;
}

struct FindWallContacts
{
    GridView grid;
    const real *x, *y, *z;
    real *vx, *vy, *vz;
    const std::int8_t* kind;
    const std::int32_t* tag;
    const CellIndex* list;
    WendlandC2 kernel;
    WallNoPenetration contact;
    ContactNormals normals;

    struct NearWalls
    {
        const FindWallContacts& pass;
        Vec3 awayFromWall;
        real nearest2;
        SPH_HD void operator()(std::size_t w, real dx, real dy, real dz, real r2)
        {
            if (pass.kind[w] != std::int8_t(ParticleKind::wall)) return;
            awayFromWall += Vec3(dx, dy, dz) * pass.kernel.value(sqrt(r2));
            if (r2 < nearest2) nearest2 = r2;
        }
    };

    SPH_HD void operator()(std::size_t k) const
    {
        const std::size_t a = list[k];
        if (tag[a] & tagClamped)
        {
            normals.store(k, Vec3());
            return;
        }
        const real radius = kernel.supportRadius();
        NearWalls walls{*this, Vec3(), radius * radius};
        forEachNeighbour(grid, x, y, z, a, radius, walls);
        const Vec3 n = contact.contactNormal(walls.awayFromWall, sqrt(walls.nearest2));
        normals.store(k, n);
        constrainVector(vx, vy, vz, a, n);
    }
};

struct ConstrainAcceleration
{
    const CellIndex* list;
    real *ax, *ay, *az;
    ContactNormals normals;
    real* structureAcceleration;  // 3 n, with water (eq. 9 uses it), else nullptr
    std::size_t n;
    SPH_HD void operator()(std::size_t k) const
    {
        const std::size_t a = list[k];
        const Vec3 normal = normals.load(k);
        constrainVector(ax, ay, az, a, normal);
        if (structureAcceleration)
            constrainVector(structureAcceleration, structureAcceleration + n, structureAcceleration + 2 * n, a, normal);
    }
};
}
