// Mat3 / SymMat3 algebra and the kernel-gradient correction's robust inverse.
#include "solid/kernelGradientCorrection.H"
#include "sphCore/mat3.H"
#include <gtest/gtest.h>
#include <limits>

using namespace sph;

namespace
{
const real tol = 20 * std::numeric_limits<real>::epsilon();

void expectNear(const Mat3& A, const Mat3& B, real t)
{
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(A(r, c), B(r, c), t) << "(" << r << "," << c << ")";
}
}

TEST(Mat3, ProductTransposeTraceDeterminant)
{
    const Mat3 A(1, 2, 3, 4, 5, 6, 7, 8, 10), B(2, 0, 1, 1, 3, 0, 0, 1, 4);
    expectNear(A * B, Mat3(4, 9, 13, 13, 21, 28, 22, 34, 47), 0);
    expectNear(transpose(A), Mat3(1, 4, 7, 2, 5, 8, 3, 6, 10), 0);
    EXPECT_EQ(trace(A), real(16));
    EXPECT_EQ(determinant(A), real(-3));
    const Vec3 v = A * Vec3(1, -1, 2);
    EXPECT_EQ(v.x, real(5));
    EXPECT_EQ(v.y, real(11));
    EXPECT_EQ(v.z, real(19));
    expectNear(outer(Vec3(1, 2, 3), Vec3(4, 5, 6)), Mat3(4, 5, 6, 8, 10, 12, 12, 15, 18), 0);
}

TEST(Mat3, SymmetricAndSkewPartsSplitTheMatrix)
{
    const Mat3 A(1, 2, 3, 4, 5, 6, 7, 8, 10);
    const SymMat3 S = symmetricPart(A);
    const Mat3 W = skewPart(A);
    expectNear(toMat3(S) + W, A, 0);
    expectNear(transpose(W), W * real(-1), 0);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) EXPECT_EQ(S(r, c), S(c, r));
    EXPECT_EQ(S(0, 1), real(3));
    EXPECT_EQ(S(1, 2), real(7));
    EXPECT_EQ(S(0, 2), real(5));
    EXPECT_NEAR(trace(deviatoric(S)), 0, tol * 16);
    EXPECT_NEAR(determinant(S), determinant(toMat3(S)), tol * 100);
    EXPECT_EQ(doubleDot(S, SymMat3::identity()), trace(S));
    const Vec3 v = S * Vec3(1, -1, 2);
    const Vec3 w = toMat3(S) * Vec3(1, -1, 2);
    EXPECT_EQ(v.x, w.x);
    EXPECT_EQ(v.y, w.y);
    EXPECT_EQ(v.z, w.z);
}

TEST(KernelGradientCorrection, InverseOfRegularMatrix)
{
    const Mat3 A(0.4, 0.1, -0.05, 0.1, 0.35, 0.02, -0.05, 0.02, 0.5);
    const Mat3 B = KernelGradientCorrection{}.invert(A);
    expectNear(A * B, Mat3::identity(), tol);
    expectNear(B * A, Mat3::identity(), tol);
}

TEST(KernelGradientCorrection, DegenerateMatrixFallsBackToIdentity)
{
    const KernelGradientCorrection c;
    expectNear(c.invert(Mat3()), Mat3::identity(), 0);                       // isolated particle, A = 0
    expectNear(c.invert(Mat3(1, 0, 0, 0, 1, 0, 0, 0, 0)), Mat3::identity(), 0);  // partners on a plane
    const Mat3 nearlySingular(1, 0, 0, 0, 1, 0, 0, 0, 1e-6);
    expectNear(c.invert(nearlySingular), Mat3::identity(), 0);
    // the test is scale-free: a well-conditioned but tiny A is inverted
    const Mat3 small = Mat3::identity() * real(1e-3);
    expectNear(c.invert(small), Mat3::identity() * real(1e3), real(1e3) * tol);
}
