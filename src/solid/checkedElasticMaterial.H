// Host-side construction of an ElasticMaterial from user input, with the
// checks the device code does not make. Not for device code (strings, throws).
#pragma once
#include "solid/elasticMaterial.H"
#include "sphCore/fatalError.H"
#include <cmath>
#include <string>

namespace sph
{
// name: the material's dictionary name, for the message; where: its entry
inline ElasticMaterial checkedElasticMaterial(double E, double nu, double rho0, const std::string& name,
                                              const SourceLocation& where = {})
{
    auto fail = [&](const std::string& what) {
        throw FatalError("Bad elastic material", "material '" + name + "': " + what, where);
    };
    if (!(std::isfinite(E) && E > 0)) fail("Young's modulus E must be > 0, got " + std::to_string(E));
    if (!(std::isfinite(nu) && nu > -1 && nu < 0.5))
        fail("Poisson's ratio nu must satisfy -1 < nu < 0.5 (the bulk modulus E/(3(1-2nu)) "
             "is infinite or negative otherwise), got " + std::to_string(nu));
    if (!(std::isfinite(rho0) && rho0 > 0)) fail("density rho0 must be > 0, got " + std::to_string(rho0));
    return ElasticMaterial::from(real(E), real(nu), real(rho0));
}
}
