// What generateParticles() builds: the initial particle state and the tables
// that describe it (bodies, materials, probes, voids, warnings).
#pragma once
#include "latticeBox.H"
#include "sphCore/particleFields.H"
#include "sphCore/particleKind.H"
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sph
{
inline constexpr const char* tractionStressFieldName = fieldName::tractionStress;

struct TractionZoneInfo
{
    std::string name;
    std::array<double, 3> stress{0, 0, 0};
    double rampTime = 0;
    std::size_t particles = 0;
};

struct BodyInfo
{
    std::string name;
    ParticleKind kind = ParticleKind::fluid;
    int material = -1;                  // index into GeneratedCase::materials
    std::size_t particles = 0;          // kept
    std::size_t removedOutsideDomain = 0;
    std::size_t clamped = 0;            // solids: particles tagged tagClamped
    std::vector<TractionZoneInfo> traction;
    std::string initialVelocity;        // solids: the model's description ("" at rest)
    double maxInitialSpeed = 0;         // largest |v| of the body's initial velocity [m/s]
};

struct ProbeInfo
{
    std::string name;
    int body = -1;
    std::int64_t particleId = -1;
    Point requested, position;          // asked-for point and the tagged particle's position
    double distance = 0;
};

struct VoidInfo
{
    std::string name;
    std::size_t removed = 0;            // particles of all bodies removed by this void
};

struct GeneratedCase
{
    ParticleFields particles;
    std::vector<BodyInfo> bodies;       // index = the "body" field
    std::vector<std::string> materials; // index = the "material" field
    std::vector<ProbeInfo> probes;
    std::vector<VoidInfo> voids;
    std::vector<std::string> warnings;  // geometry that is allowed but probably unintended
    double dp = 0, h = 0;
    Box domain;
    unsigned periodic = 0;              // bit k: axis k is periodic (blockParticlesSpec.H)
};
}
