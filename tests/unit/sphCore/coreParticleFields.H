// The fields every particle state carries (as blockParticles writes them),
// zero-filled, for tests that build a scene by hand.
#pragma once
#include "sphCore/hostDevice.H"
#include "sphCore/particleFields.H"

namespace sph::test
{
inline ParticleFields coreParticleFields(std::size_t n)
{
    ParticleFields f(n);
    f.add<real>(fieldName::position, 3);
    f.add<real>(fieldName::velocity, 3);
    f.add<real>(fieldName::density);
    f.add<real>(fieldName::pressure);
    f.add<real>(fieldName::mass);
    f.add<std::int8_t>(fieldName::kind);
    f.add<std::int32_t>(fieldName::tag);
    f.add<std::int32_t>(fieldName::body);
    f.add<std::int64_t>(fieldName::id);
    return f;
}
}
