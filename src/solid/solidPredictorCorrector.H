// Predictor-corrector update of a solid particle's strain tensor and
// deviatoric stress, Algorithm 1 of the paper:
//   predictor:  y^{n+1/2} = y^n + dt/2 ydot^n
//   corrector:  y^{n+1/2} = y^n + dt/2 ydot^{n+1/2}
//   final:      y^{n+1}   = 2 y^{n+1/2} - y^n
// for y = (epsilon, S), ydot = (epsdot of eq. 17, Sdot of eq. 16). Position,
// velocity and density of the solid follow the same scheme
// (integration/predictorCorrector.H).
#pragma once
#include "sphCore/mat3.H"

namespace sph
{
struct SolidConstitutiveState
{
    SymMat3 strain;            // epsilon (integrated strain rate)
    SymMat3 deviatoricStress;  // S
};

struct SolidPredictorCorrector
{
    real dt;  // full time step

    // predictor (rates at n) and corrector (rates at n+1/2): y^n + dt/2 ydot
    SPH_HD SolidConstitutiveState halfStep(const SolidConstitutiveState& yn, const SymMat3& strainRate,
                                           const SymMat3& stressRate) const
    {
        const real h = real(0.5) * dt;
        return {yn.strain + strainRate * h, yn.deviatoricStress + stressRate * h};
    }

    // final update: 2 y^{n+1/2} - y^n
    SPH_HD static SolidConstitutiveState finish(const SolidConstitutiveState& yHalf,
                                                const SolidConstitutiveState& yn)
    {
        return {yHalf.strain * real(2) - yn.strain, yHalf.deviatoricStress * real(2) - yn.deviatoricStress};
    }
};
}
