// Small 3x3 matrix value types for host and device code (no Eigen on the
// device): Mat3T, a general matrix (velocity gradient, spin, kernel-gradient
// correction), and SymMat3T, a symmetric tensor stored as 6 components
// (strain, strain rate, deviatoric and Cauchy stress).
#pragma once
#include "sphCore/hostDevice.H"
#include "sphCore/vec3.H"
#include <cmath>

namespace sph
{
template <class T>
struct Mat3T
{
    T a[3][3];  // a[row][column]

    SPH_HD Mat3T() : a{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}} {}
    SPH_HD Mat3T(T xx, T xy, T xz, T yx, T yy, T yz, T zx, T zy, T zz)
        : a{{xx, xy, xz}, {yx, yy, yz}, {zx, zy, zz}} {}

    SPH_HD static Mat3T identity() { return Mat3T(1, 0, 0, 0, 1, 0, 0, 0, 1); }

    SPH_HD T& operator()(int r, int c) { return a[r][c]; }
    SPH_HD T operator()(int r, int c) const { return a[r][c]; }

    SPH_HD Mat3T& operator+=(const Mat3T& o)
    {
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) a[r][c] += o.a[r][c];
        return *this;
    }
    SPH_HD Mat3T& operator-=(const Mat3T& o)
    {
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) a[r][c] -= o.a[r][c];
        return *this;
    }
    SPH_HD Mat3T& operator*=(T s)
    {
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) a[r][c] *= s;
        return *this;
    }
};

// Symmetric tensor: the 6 independent components by name.
template <class T>
struct SymMat3T
{
    T xx, yy, zz, xy, yz, xz;

    SPH_HD SymMat3T() : xx(0), yy(0), zz(0), xy(0), yz(0), xz(0) {}
    SPH_HD SymMat3T(T xx_, T yy_, T zz_, T xy_, T yz_, T xz_)
        : xx(xx_), yy(yy_), zz(zz_), xy(xy_), yz(yz_), xz(xz_) {}

    SPH_HD static SymMat3T identity() { return SymMat3T(1, 1, 1, 0, 0, 0); }

    // component (r, c) == (c, r)
    SPH_HD T operator()(int r, int c) const
    {
        if (r == c) return r == 0 ? xx : (r == 1 ? yy : zz);
        const int s = r + c;  // 1: xy, 3: yz, 2: xz
        return s == 1 ? xy : (s == 3 ? yz : xz);
    }

    SPH_HD SymMat3T& operator+=(const SymMat3T& o)
    {
        xx += o.xx; yy += o.yy; zz += o.zz; xy += o.xy; yz += o.yz; xz += o.xz;
        return *this;
    }
    SPH_HD SymMat3T& operator-=(const SymMat3T& o)
    {
        xx -= o.xx; yy -= o.yy; zz -= o.zz; xy -= o.xy; yz -= o.yz; xz -= o.xz;
        return *this;
    }
    SPH_HD SymMat3T& operator*=(T s)
    {
        xx *= s; yy *= s; zz *= s; xy *= s; yz *= s; xz *= s;
        return *this;
    }
};

template <class T> SPH_HD SPH_INLINE Mat3T<T> operator+(Mat3T<T> A, const Mat3T<T>& B) { return A += B; }
template <class T> SPH_HD SPH_INLINE Mat3T<T> operator-(Mat3T<T> A, const Mat3T<T>& B) { return A -= B; }
template <class T> SPH_HD SPH_INLINE Mat3T<T> operator*(Mat3T<T> A, T s) { return A *= s; }
template <class T> SPH_HD SPH_INLINE Mat3T<T> operator*(T s, Mat3T<T> A) { return A *= s; }

template <class T> SPH_HD SPH_INLINE SymMat3T<T> operator+(SymMat3T<T> A, const SymMat3T<T>& B) { return A += B; }
template <class T> SPH_HD SPH_INLINE SymMat3T<T> operator-(SymMat3T<T> A, const SymMat3T<T>& B) { return A -= B; }
template <class T> SPH_HD SPH_INLINE SymMat3T<T> operator*(SymMat3T<T> A, T s) { return A *= s; }
template <class T> SPH_HD SPH_INLINE SymMat3T<T> operator*(T s, SymMat3T<T> A) { return A *= s; }

// (a b^T)^{rc} = a^r b^c
template <class T>
SPH_HD SPH_INLINE Mat3T<T> outer(const Vec3T<T>& a, const Vec3T<T>& b)
{
    return Mat3T<T>(a.x * b.x, a.x * b.y, a.x * b.z,
                    a.y * b.x, a.y * b.y, a.y * b.z,
                    a.z * b.x, a.z * b.y, a.z * b.z);
}

template <class T>
SPH_HD SPH_INLINE Mat3T<T> transpose(const Mat3T<T>& A)
{
    Mat3T<T> R;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) R.a[r][c] = A.a[c][r];
    return R;
}

template <class T>
SPH_HD SPH_INLINE Mat3T<T> operator*(const Mat3T<T>& A, const Mat3T<T>& B)
{
    Mat3T<T> R;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            R.a[r][c] = A.a[r][0] * B.a[0][c] + A.a[r][1] * B.a[1][c] + A.a[r][2] * B.a[2][c];
    return R;
}

template <class T>
SPH_HD SPH_INLINE Vec3T<T> operator*(const Mat3T<T>& A, const Vec3T<T>& v)
{
    return Vec3T<T>(A.a[0][0] * v.x + A.a[0][1] * v.y + A.a[0][2] * v.z,
                    A.a[1][0] * v.x + A.a[1][1] * v.y + A.a[1][2] * v.z,
                    A.a[2][0] * v.x + A.a[2][1] * v.y + A.a[2][2] * v.z);
}

template <class T>
SPH_HD SPH_INLINE Vec3T<T> operator*(const SymMat3T<T>& S, const Vec3T<T>& v)
{
    return Vec3T<T>(S.xx * v.x + S.xy * v.y + S.xz * v.z,
                    S.xy * v.x + S.yy * v.y + S.yz * v.z,
                    S.xz * v.x + S.yz * v.y + S.zz * v.z);
}

template <class T> SPH_HD SPH_INLINE T trace(const Mat3T<T>& A) { return A.a[0][0] + A.a[1][1] + A.a[2][2]; }
template <class T> SPH_HD SPH_INLINE T trace(const SymMat3T<T>& S) { return S.xx + S.yy + S.zz; }

template <class T>
SPH_HD SPH_INLINE T determinant(const Mat3T<T>& A)
{
    return A.a[0][0] * (A.a[1][1] * A.a[2][2] - A.a[1][2] * A.a[2][1])
         - A.a[0][1] * (A.a[1][0] * A.a[2][2] - A.a[1][2] * A.a[2][0])
         + A.a[0][2] * (A.a[1][0] * A.a[2][1] - A.a[1][1] * A.a[2][0]);
}

template <class T>
SPH_HD SPH_INLINE T determinant(const SymMat3T<T>& S)
{
    return S.xx * (S.yy * S.zz - S.yz * S.yz) - S.xy * (S.xy * S.zz - S.yz * S.xz)
         + S.xz * (S.xy * S.yz - S.yy * S.xz);
}

// S:S = sum_rc S^{rc} S^{rc}
template <class T>
SPH_HD SPH_INLINE T doubleDot(const SymMat3T<T>& A, const SymMat3T<T>& B)
{
    return A.xx * B.xx + A.yy * B.yy + A.zz * B.zz + T(2) * (A.xy * B.xy + A.yz * B.yz + A.xz * B.xz);
}

template <class T>
SPH_HD SPH_INLINE Mat3T<T> toMat3(const SymMat3T<T>& S)
{
    return Mat3T<T>(S.xx, S.xy, S.xz, S.xy, S.yy, S.yz, S.xz, S.yz, S.zz);
}

// (A + A^T)/2
template <class T>
SPH_HD SPH_INLINE SymMat3T<T> symmetricPart(const Mat3T<T>& A)
{
    const T h = T(0.5);
    return SymMat3T<T>(A.a[0][0], A.a[1][1], A.a[2][2],
                       h * (A.a[0][1] + A.a[1][0]), h * (A.a[1][2] + A.a[2][1]),
                       h * (A.a[0][2] + A.a[2][0]));
}

// (A - A^T)/2
template <class T>
SPH_HD SPH_INLINE Mat3T<T> skewPart(const Mat3T<T>& A)
{
    const T h = T(0.5);
    const T xy = h * (A.a[0][1] - A.a[1][0]);
    const T yz = h * (A.a[1][2] - A.a[2][1]);
    const T xz = h * (A.a[0][2] - A.a[2][0]);
    return Mat3T<T>(0, xy, xz, -xy, 0, yz, -xz, -yz, 0);
}

// S - (tr S / 3) I
template <class T>
SPH_HD SPH_INLINE SymMat3T<T> deviatoric(const SymMat3T<T>& S)
{
    const T m = trace(S) / T(3);
    return SymMat3T<T>(S.xx - m, S.yy - m, S.zz - m, S.xy, S.yz, S.xz);
}

using Mat3 = Mat3T<real>;
using SymMat3 = SymMat3T<real>;
}
