// What blockParticles reports about a generated case: particle counts per kind
// and per body, an estimate of the device memory, and the largest stable time
// step of the initial state.
#pragma once
#include "blockParticlesSpec.H"
#include "generatedCase.H"
#include <cstddef>
#include <string>

namespace sph
{
// Estimate, not a measurement: the fields of the generated state plus the
// neighbour grid (per particle a uint32 cell key and a uint32 index, both
// double-buffered for the sort: 16 bytes; per cell of size 2h over the domain
// a uint32 start and end: 8 bytes). The solver's work arrays (rates,
// predictor copies, stresses, pseudo-springs) come on top.
struct DeviceMemoryEstimate
{
    std::size_t particles = 0;
    std::size_t fieldBytesPerParticle = 0;
    std::size_t gridBytesPerParticle = 16;
    std::size_t cells = 0;
    std::size_t bytesPerCell = 8;
    std::size_t total() const
    {
        return particles * (fieldBytesPerParticle + gridBytesPerParticle) + cells * bytesPerCell;
    }
};

DeviceMemoryEstimate estimateDeviceMemory(const GeneratedCase& g);

// fluid/timeStepLimits.H evaluated for the initial state (|v|max: the largest
// initial speed of the solids' initialVelocity, 0 without one). cMax is the
// largest of the fluid sound speeds c0 and the solids' P-wave speeds
// sqrt(E (1-nu) / ((1+nu)(1-2nu) rho)) of the materials in use; the viscous
// limit is the smallest over the fluids in use.
struct StableTimeStep
{
    double cMax = 0;
    double maxSpeed = 0;  // |v|max of the initial state [m/s]
    double acoustic = 0, viscous = 0, bodyForce = 0;
    double limit() const;  // the smallest of the three
};

StableTimeStep stableTimeStep(const BlockParticlesSpec& spec, const GeneratedCase& g);

// Tables of particles per kind and per body (with removed counts, traction zones
// and initial velocities), voids, probes, warnings
std::string particleTables(const GeneratedCase& g);
}
