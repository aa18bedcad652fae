// What a particle is; stored per particle as an int8 field "kind".
#pragma once
#include <cstdint>

namespace sph
{
enum class ParticleKind : std::int8_t
{
    fluid = 0,  // weakly compressible water (paper section 2)
    wall  = 1,  // rigid boundary particle, generalized wall (Adami et al. 2012)
    solid = 2   // pseudo-spring ESPH structure particle (paper section 3)
};

inline constexpr int numParticleKinds = 3;
inline const char* particleKindName(ParticleKind k)
{
    switch (k)
    {
        case ParticleKind::fluid: return "fluid";
        case ParticleKind::wall: return "wall";
        case ParticleKind::solid: return "solid";
    }
    return "unknown";
}
}
