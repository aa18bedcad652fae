// Artificial viscosity between solid particles: the Monaghan form of paper
// eqs. (7)-(8), written once in fluid/artificialViscosity.H, used with the
// solid's constant sound speed c = sqrt(K/rho0) as c_bar_ij (both partners of
// a pseudo-spring belong to the same body and material). The paper uses
// beta1 = beta2 = 1.5 for the rubber gate.
#pragma once
#include "fluid/artificialViscosity.H"
#include "solid/elasticMaterial.H"

namespace sph
{
SPH_HD SPH_INLINE ArtificialViscosity solidArtificialViscosity(const ElasticMaterial& material, real h, real beta1,
                                                               real beta2)
{
    return ArtificialViscosity(TaitEos(material.rho0, material.bulkSoundSpeed()), h, beta1, beta2,
                               SoundSpeedModel::reference);
}
}
