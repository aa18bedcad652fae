// Constitutive update of a bar under uniaxial stress (functor level): the
// strain rate diag(r, -nu r, -nu r) with omega = 0 is integrated with the
// paper's predictor-corrector (eq. 16 for S, eq. 17 for epsilon); the
// pressure follows from the linear EOS with the density of the continuity
// equation, rho = rho0 exp(-tr epsilon) for this homogeneous history. Then
// sigma = S - p I must give sigma_xx = E eps_xx and sigma_yy = sigma_zz = 0.
#include "solid/deviatoricStressRate.H"
#include "solid/elasticMaterial.H"
#include "solid/solidMomentum.H"
#include "solid/solidPredictorCorrector.H"
#include <gtest/gtest.h>
#include <cmath>

using namespace sph;

namespace
{
void runUniaxial(double E, double nu)
{
    const ElasticMaterial mat = ElasticMaterial::from(real(E), real(nu), real(2000));
    const DeviatoricStressRate rate{mat.mu};
    const double r = 2.0, T = 1e-3;  // final axial strain 2e-3
    const int steps = 200;
    const SolidPredictorCorrector pc{real(T / steps)};
    const SymMat3 epsdot(real(r), real(-nu * r), real(-nu * r), 0, 0, 0);

    SolidConstitutiveState y;
    for (int s = 0; s < steps; ++s)
    {
        const SolidConstitutiveState half = pc.halfStep(y, epsdot, rate(epsdot, y.deviatoricStress, Mat3()));
        const SolidConstitutiveState corr = pc.halfStep(y, epsdot, rate(epsdot, half.deviatoricStress, Mat3()));
        y = SolidPredictorCorrector::finish(corr, y);
    }
    const double eps = r * T;
    EXPECT_NEAR(y.strain.xx, eps, 1e-5 * eps);
    EXPECT_NEAR(y.strain.yy, -nu * eps, 1e-5 * eps);

    const real rho = mat.rho0 * std::exp(-trace(y.strain));
    const SymMat3 sigma = cauchyStress(y.deviatoricStress, mat.pressure(rho));
    EXPECT_NEAR(sigma.xx, E * eps, 1e-3 * E * eps);
    EXPECT_NEAR(sigma.yy, 0, 1e-3 * E * eps);
    EXPECT_NEAR(sigma.zz, 0, 1e-3 * E * eps);
    EXPECT_NEAR(sigma.xy, 0, 0);
}
}

TEST(UniaxialStress, StressEqualsYoungsModulusTimesStrainForGlass) { runUniaxial(70e9, 0.22); }
TEST(UniaxialStress, StressEqualsYoungsModulusTimesStrainForSteelLikeMaterial) { runUniaxial(200e9, 0.3); }
