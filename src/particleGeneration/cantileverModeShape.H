// First bending mode of a cantilever (Euler-Bernoulli, clamped at s = 0, free
// at s = L), normalised to 1 at the free end: the initial velocity profile of
// the oscillating plate of Gray, Monaghan & Swift (2001), also used by PySPH
// (oscillating_plate.py) and SPHinXsys (oscillating_beam.cpp):
//   phi(s) = [M (cos ks - cosh ks) - N (sin ks - sinh ks)] / Q,  k = kL/L,
//   M = sin kL + sinh kL,  N = cos kL + cosh kL,  Q = 2 (cos kL sinh kL - sin kL cosh kL)
// so phi(0) = 0, phi'(0) = 0 and phi(L) = 1 for any kL; kL = 1.8751040687 is
// the first root of cos kL cosh kL = -1 (the first mode).
#pragma once
#include "sphCore/hostDevice.H"
#include <cmath>

namespace sph
{
template <class T>
struct CantileverModeShapeT
{
    static constexpr double firstModeKL = 1.8751040687;

    T length;  // L, free length
    T kL;

    // phi at the distance s >= 0 from the clamped root
    SPH_HD T operator()(T s) const
    {
        using std::cos;
        using std::cosh;
        using std::sin;
        using std::sinh;
        const T M = sin(kL) + sinh(kL), N = cos(kL) + cosh(kL);
        const T Q = T(2) * (cos(kL) * sinh(kL) - sin(kL) * cosh(kL));
        const T ks = kL * s / length;
        return (M * (cos(ks) - cosh(ks)) - N * (sin(ks) - sinh(ks))) / Q;
    }
};

using CantileverModeShape = CantileverModeShapeT<double>;
}
