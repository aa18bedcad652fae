// Small 3-vector value type usable in host and device code.
#pragma once
#include "hostDevice.H"
#include <cmath>

namespace sph
{
template <class T>
struct Vec3T
{
    T x, y, z;

    SPH_HD Vec3T() : x(0), y(0), z(0) {}
    SPH_HD Vec3T(T a, T b, T c) : x(a), y(b), z(c) {}

    SPH_HD Vec3T& operator+=(const Vec3T& o) { x += o.x; y += o.y; z += o.z; return *this; }
    SPH_HD Vec3T& operator-=(const Vec3T& o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
    SPH_HD Vec3T& operator*=(T s) { x *= s; y *= s; z *= s; return *this; }
    SPH_HD T operator[](int k) const { return k == 0 ? x : (k == 1 ? y : z); }
};

template <class T> SPH_HD SPH_INLINE Vec3T<T> operator+(Vec3T<T> a, const Vec3T<T>& b) { return a += b; }
template <class T> SPH_HD SPH_INLINE Vec3T<T> operator-(Vec3T<T> a, const Vec3T<T>& b) { return a -= b; }
template <class T> SPH_HD SPH_INLINE Vec3T<T> operator-(const Vec3T<T>& a) { return Vec3T<T>(-a.x, -a.y, -a.z); }
template <class T> SPH_HD SPH_INLINE Vec3T<T> operator*(Vec3T<T> a, T s) { return a *= s; }
template <class T> SPH_HD SPH_INLINE Vec3T<T> operator*(T s, Vec3T<T> a) { return a *= s; }
template <class T> SPH_HD SPH_INLINE T dot(const Vec3T<T>& a, const Vec3T<T>& b) { return a.x*b.x + a.y*b.y + a.z*b.z; }
template <class T> SPH_HD SPH_INLINE T norm2(const Vec3T<T>& a) { return dot(a, a); }
template <class T> SPH_HD SPH_INLINE T norm(const Vec3T<T>& a) { return sqrt(norm2(a)); }

using Vec3 = Vec3T<real>;
}
