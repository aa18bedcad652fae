// (1 + x)^a - 1 for a fixed exponent a, without a pow call where |x| is small.
//
// For |x| <= 1/16 it is the binomial series x (c_1 + x (c_2 + ... x c_K)),
// c_k = a (a - 1) ... (a - k + 1) / k!, the coefficients computed once by the
// constructor; beyond, pow(1 + x, a) - 1. For 0 < a <= 1 (the 1/gamma of the
// Tait law's inverse) |c_k| <= a / k, so the series' truncation error
// relative to the leading term a x is below (1/16)^K / (K + 1): 8.5e-9 for
// the K = 6 terms of single precision, 9.3e-19 for the K = 14 of double.
// Near 0 the series keeps the digits that "pow(1 + x, a) - 1" loses to the
// rounding of 1 + x. Used per neighbour pair by the continuity equation's
// hydrostatic correction (fluid/continuity.H), where |x| is about 1e-3:
// there it replaces one pow call of a pair by K fused multiply-adds.
#pragma once
#include "hostDevice.H"
#include <cmath>

namespace sph
{
template <class T>
struct PowerIncrementT
{
    static constexpr int terms = sizeof(T) <= 4 ? 6 : 14;
    static constexpr double seriesRange = 1.0 / 16;
    T a;
    T c[terms];  // c_k = binomial(a, k + 1)

    SPH_HD explicit PowerIncrementT(T exponent) : a(exponent)
    {
        double ck = 1;
        for (int k = 0; k < terms; ++k)
        {
            ck *= (double(exponent) - k) / (k + 1);
            c[k] = T(ck);
        }
    }

    SPH_HD T operator()(T x) const
    {
        if (!(x <= T(seriesRange) && x >= T(-seriesRange))) return std::pow(T(1) + x, a) - T(1);
        T s = c[terms - 1];
        for (int k = terms - 2; k >= 0; --k) s = s * x + c[k];
        return s * x;
    }
};
}
