// Shepard-normalised SPH interpolation at a point p with the Wendland C2
// kernel (sphCore/wendlandKernel.H, support 2h):
//   f(p) = sum_j V_j f_j W(|p - x_j|) / sum_j V_j W(|p - x_j|),   V_j = m_j / rho_j
// Exact for a constant field everywhere and for a linear field wherever the
// neighbours are placed symmetrically about p; O(h^2)-close for a linear field
// in the interior of a lattice. With no particle within 2h the values are NaN.
#pragma once
#include <array>
#include <cstddef>
#include <vector>

namespace sph
{
struct ShepardSample
{
    std::size_t neighbours = 0;  // particles within the support 2h
    std::vector<double> values;  // one per field, NaN when neighbours == 0
};

// x, y, z, volume: the particles; fields: per-particle values to interpolate
ShepardSample shepardInterpolate(const std::array<double, 3>& p, const std::vector<double>& x,
                                 const std::vector<double>& y, const std::vector<double>& z,
                                 const std::vector<double>& volume,
                                 const std::vector<const std::vector<double>*>& fields, double h);
}
