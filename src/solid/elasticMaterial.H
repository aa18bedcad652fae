// Linear elastic solid material (paper section 3.2): moduli derived from
// Young's modulus E and Poisson's ratio nu, and the linear equation of state
// p = K (rho/rho0 - 1) for the hydrostatic pressure of the solid.
// from() does no validation; host code reading input uses
// checkedElasticMaterial() (checkedElasticMaterial.H), which rejects nu >= 0.5.
#pragma once
#include "sphCore/hostDevice.H"
#include <cmath>

namespace sph
{
struct ElasticMaterial
{
    real E;     // Young's modulus [Pa]
    real nu;    // Poisson's ratio [-], -1 < nu < 0.5
    real rho0;  // reference density [kg/m^3]
    real K;     // bulk modulus E / (3 (1 - 2 nu)) [Pa]
    real mu;    // shear modulus E / (2 (1 + nu)) [Pa]

    SPH_HD static ElasticMaterial from(real E, real nu, real rho0)
    {
        return ElasticMaterial{E, nu, rho0, E / (real(3) * (real(1) - real(2) * nu)),
                               E / (real(2) * (real(1) + nu))};
    }

    // section 3.2, linear EOS: p_r = K (rho/rho0 - 1)
    SPH_HD real pressure(real rho) const { return K * (rho / rho0 - real(1)); }

    // sound speed of the linear EOS, sqrt(dp/drho) = sqrt(K/rho0): the c of the
    // artificial viscosity (eq. 7) between solid particles
    SPH_HD real bulkSoundSpeed() const { return sqrt(K / rho0); }

    // fastest elastic wave, sqrt((K + 4 mu/3)/rho0): the speed for the CFL limit
    SPH_HD real longitudinalWaveSpeed() const { return sqrt((K + real(4) * mu / real(3)) / rho0); }
};
}
