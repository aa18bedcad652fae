// Shared helpers of the fluid unit tests: precision-aware tolerance and lattices.
#pragma once
#include "sphCore/vec3.H"
#include <cmath>
#include <type_traits>
#include <vector>

namespace sph::test
{
// relative round-off tolerance of the working precision
inline constexpr double roundOff = std::is_same<real, float>::value ? 2e-5 : 1e-12;

inline double relErr(double value, double expected) { return std::abs(value - expected) / std::abs(expected); }

// cubic lattice points k*dp, |k_a| <= n, optionally keeping only those accepted by keep(point)
template <class T, class Keep>
std::vector<Vec3T<T>> cubicLattice(T dp, int n, Keep keep)
{
    std::vector<Vec3T<T>> pts;
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j)
            for (int k = -n; k <= n; ++k)
            {
                const Vec3T<T> x(T(i) * dp, T(j) * dp, T(k) * dp);
                if (keep(x)) pts.push_back(x);
            }
    return pts;
}
template <class T>
std::vector<Vec3T<T>> cubicLattice(T dp, int n)
{
    return cubicLattice<T>(dp, n, [](const Vec3T<T>&) { return true; });
}

// independent double-precision Wendland C2 (3D) for hand calculations
inline double wendlandW(double r, double h)
{
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    return 21.0 / (16.0 * M_PI * h * h * h) * std::pow(1.0 - q / 2.0, 4) * (2.0 * q + 1.0);
}
inline double wendlandDWdr(double r, double h)
{
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    return 21.0 / (16.0 * M_PI * h * h * h) * (-5.0 * q) * std::pow(1.0 - q / 2.0, 3) / h;
}
}
