// Wendland C2 smoothing kernel in 3D (paper section 2, Wendland 1995), support
// radius 2h, q = r/h:
//   W(q) = alphaD (1 - q/2)^4 (2q + 1),   alphaD = 21 / (16 pi h^3)
//   dW/dr = -5 alphaD q (1 - q/2)^3 / h
// gradientFactor(r) = (dW/dr)/r = -5 alphaD (1 - q/2)^3 / h^2 is finite at r = 0,
// so grad_i W_ij = x_ij * gradientFactor(|x_ij|) with x_ij = x_i - x_j.
#pragma once
#include "hostDevice.H"
#include "vec3.H"

namespace sph
{
template <class T>
struct WendlandC2T
{
    T h;        // smoothing length
    T radius;   // 2h
    T invH;     // 1/h
    T alphaD;   // 21/(16 pi h^3)

    SPH_HD explicit WendlandC2T(T smoothingLength)
        : h(smoothingLength), radius(T(2) * smoothingLength), invH(T(1) / smoothingLength),
          alphaD(T(21) / (T(16) * T(3.14159265358979323846)) * invH * invH * invH)
    {}

    // kernel support radius 2h: W and its gradient vanish for r >= 2h
    SPH_HD T supportRadius() const { return radius; }

    // W(r)
    SPH_HD T value(T r) const
    {
        if (r >= radius) return T(0);
        const T q = r * invH;
        const T a = T(1) - T(0.5) * q;
        const T a2 = a * a;
        return alphaD * a2 * a2 * (T(2) * q + T(1));
    }

    // W(0) = alphaD
    SPH_HD T valueAtZero() const { return alphaD; }

    // (dW/dr)/r; negative inside the support, zero outside
    SPH_HD T gradientFactor(T r) const
    {
        if (r >= radius) return T(0);
        const T q = r * invH;
        const T a = T(1) - T(0.5) * q;
        return T(-5) * alphaD * a * a * a * invH * invH;
    }

    // grad_i W(|x_ij|) for x_ij = x_i - x_j
    SPH_HD Vec3T<T> gradient(const Vec3T<T>& xij) const { return xij * gradientFactor(norm(xij)); }
};

using WendlandC2 = WendlandC2T<real>;
}
