// Test helper: a block of particles on a simple-cubic lattice, optionally
// randomly perturbed, with component-array coordinates for the spring builder.
#pragma once
#include "sphCore/vec3.H"
#include <random>
#include <vector>

namespace sph::test
{
struct Lattice
{
    std::vector<real> x, y, z;
    std::size_t size() const { return x.size(); }
    Vec3 at(std::size_t i) const { return Vec3(x[i], y[i], z[i]); }
};

// nx*ny*nz particles at origin + dp*(i, j, k) + perturbation uniform in
// [-jitter, jitter]*dp per component; index = (i*ny + j)*nz + k
inline Lattice makeLattice(int nx, int ny, int nz, double dp, double jitter = 0, Vec3T<double> origin = {},
                           unsigned seed = 7)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-jitter, jitter);
    Lattice L;
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j)
            for (int k = 0; k < nz; ++k)
            {
                L.x.push_back(real(origin.x + dp * (i + u(rng))));
                L.y.push_back(real(origin.y + dp * (j + u(rng))));
                L.z.push_back(real(origin.z + dp * (k + u(rng))));
            }
    return L;
}
}
