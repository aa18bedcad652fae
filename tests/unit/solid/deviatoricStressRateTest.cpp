// Jaumann deviatoric stress rate, eq. (16): elastic part, the printed
// rotation terms, and objectivity under rigid rotation.
#include "solid/deviatoricStressRate.H"
#include "solid/solidPredictorCorrector.H"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <limits>

using namespace sph;

namespace
{
const SymMat3 S0(2.0e5, -0.5e5, -1.5e5, 0.8e5, -0.3e5, 0.6e5);  // traceless [Pa]

double maxAbs(const SymMat3& S)
{
    return std::max({std::fabs(S.xx), std::fabs(S.yy), std::fabs(S.zz), std::fabs(S.xy), std::fabs(S.yz),
                     std::fabs(S.xz)});
}

// rigid rotation about unit axis n at rate Omega: omega = Omega [n]x
Mat3T<double> spinAbout(Vec3T<double> n, double Omega)
{
    return Mat3T<double>(0, -n.z, n.y, n.z, 0, -n.x, -n.y, n.x, 0) * Omega;
}

// Rodrigues: R = exp(theta [n]x)
Mat3T<double> rotation(Vec3T<double> n, double theta)
{
    const Mat3T<double> K = spinAbout(n, 1);
    return Mat3T<double>::identity() + K * std::sin(theta) + (K * K) * (1 - std::cos(theta));
}

Mat3 toReal(const Mat3T<double>& A)
{
    Mat3 R;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) R(r, c) = real(A(r, c));
    return R;
}
}

TEST(DeviatoricStressRate, ElasticPartIsTwiceShearModulusTimesDeviatoricStrainRate)
{
    const DeviatoricStressRate rate{real(1e6)};
    const SymMat3 d(3e-3, -1e-3, 1e-3, 2e-3, 0, -4e-3);  // trace 3e-3
    const SymMat3 r = rate(d, SymMat3(), Mat3());
    const double tol = 1e6 * 1e-3 * 10 * std::numeric_limits<real>::epsilon();
    EXPECT_NEAR(r.xx, 2e6 * 2e-3, tol);
    EXPECT_NEAR(r.yy, 2e6 * -2e-3, tol);
    EXPECT_NEAR(r.zz, 0, tol);
    EXPECT_NEAR(r.xy, 2e6 * 2e-3, tol);
    EXPECT_NEAR(r.yz, 0, tol);
    EXPECT_NEAR(r.xz, 2e6 * -4e-3, tol);
}

TEST(DeviatoricStressRate, RotationTermsAsPrintedEqualOmegaSMinusSOmega)
{
    const Mat3 w = toReal(spinAbout(Vec3T<double>(0.36, 0.48, 0.8), 2.0));
    const SymMat3 r = DeviatoricStressRate{real(1e6)}(SymMat3(), S0, w);
    const Mat3 expected = w * toMat3(S0) - toMat3(S0) * w;
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
            EXPECT_NEAR(r(a, b), expected(a, b), 4e5 * 10 * std::numeric_limits<real>::epsilon());
}

// A pre-stressed particle spun rigidly (epsdot = 0, omega constant) for a
// quarter turn with the paper's predictor-corrector: S(t) = R S0 R^T and the
// invariants tr S, S:S and det S stay put.
TEST(DeviatoricStressRate, ObjectiveUnderRigidRotation)
{
    const Vec3T<double> n(0.36, 0.48, 0.8);
    const double Omega = 40.0, T = 0.5 * std::acos(-1.0) / Omega;  // quarter turn
    const int steps = 500;
    const Mat3 w = toReal(spinAbout(n, Omega));
    const DeviatoricStressRate rate{real(1e6)};
    const SolidPredictorCorrector pc{real(T / steps)};

    SolidConstitutiveState y{SymMat3(), S0};
    for (int s = 0; s < steps; ++s)
    {
        const SolidConstitutiveState half = pc.halfStep(y, SymMat3(), rate(SymMat3(), y.deviatoricStress, w));
        const SolidConstitutiveState corr = pc.halfStep(y, SymMat3(), rate(SymMat3(), half.deviatoricStress, w));
        y = SolidPredictorCorrector::finish(corr, y);
    }
    const SymMat3& S = y.deviatoricStress;

    const Mat3T<double> R = rotation(n, Omega * T);
    Mat3T<double> S0d;
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) S0d(a, b) = S0(a, b);
    const Mat3T<double> expected = R * S0d * transpose(R);
    const double scale = maxAbs(S0);
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) EXPECT_NEAR(S(a, b), expected(a, b), 1e-4 * scale) << a << b;

    // the rotation really moved S: not a trivially passing comparison
    EXPECT_GT(std::fabs(S.xx - S0.xx), 0.1 * scale);

    const double J2 = doubleDot(S0, S0), I3 = determinant(S0);
    EXPECT_NEAR(trace(S), 0, 1e-4 * scale);
    EXPECT_NEAR(doubleDot(S, S), J2, 1e-4 * J2);
    EXPECT_NEAR(determinant(S), I3, 1e-4 * std::fabs(I3));
    EXPECT_NEAR(trace(y.strain), 0, 0);
}
