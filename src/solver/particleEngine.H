// The particle engine: owns the device state of one case and advances it by
// one predictor-corrector step at a time. The host driver (solverRun.cpp)
// sees only this interface; SphEngine<Exec> implements it once for both
// backends (HostExec in engineHost.cpp, CudaExec in engineCuda.cu).
#pragma once
#include "solverSettings.H"
#include "sphCore/particleFields.H"
#include "sphCore/particleKind.H"
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sph
{
// Wall time spent in each stage since the last reset (only measured when
// enabled, since it synchronises the device between stages).
struct StageTimings
{
    std::vector<std::string> names;
    std::vector<double> seconds;
    void add(const std::string& name, double s);
    void clear() { names.clear(); seconds.clear(); }
};

// What the health check after every step found wrong with a particle, in the
// order it is tested for each particle (the first failed test is reported).
enum class FaultField : std::uint8_t
{
    position,      // a non-finite component
    velocity,      // a non-finite component
    speed,         // |v| above ParticleFault::speedLimit (a runaway)
    density,       // non-finite
    densityRange,  // a fluid density outside (densityLow, densityHigh)
    pressure,      // non-finite
    solidEnergy,   // the solid's kinetic energy above the audit's bound (the fastest solid particle is named)
    fluidEnergy    // the fluid's kinetic energy above the audit's bound (the fastest fluid particle is named)
};
inline const char* faultFieldName(FaultField f)
{
    switch (f)
    {
        case FaultField::position: return "position";
        case FaultField::velocity: return "velocity";
        case FaultField::speed: return "speed";
        case FaultField::density: return "density";
        case FaultField::densityRange: return "density";
        case FaultField::pressure: return "pressure";
        case FaultField::solidEnergy: return "solid energy";
        case FaultField::fluidEnergy: return "fluid energy";
    }
    return "unknown";
}

// The first unhealthy particle of a state: the one with the lowest id (the
// index when the state has no "id" field), so the report does not depend on
// the backend or the order of the particles.
struct ParticleFault
{
    FaultField field = FaultField::position;
    std::int64_t id = -1;    // the "id" field (or the index when the state has none)
    ParticleKind kind = ParticleKind::fluid;
    std::int32_t body = -1;  // the "body" field, -1 when the state has none
    Vec3T<double> position, velocity;
    double density = 0, pressure = 0;
    double speedLimit = 0;                  // |v| bound: 100 x the fastest wave speed (fluid c0, solid c_L)
    double densityLow = 0, densityHigh = 0;  // fluid density bounds: (0.5, 2) rho0
    // the energy audit of the phase that failed (solver/energyAudit.H): its
    // kinetic energy K, the energy it was given and the bound's factor
    double auditKineticEnergy = 0, auditGivenEnergy = 0, energyAuditFactor = 0;
};

// The largest kinetic energy / bound of the solid's and the fluid's energy
// audit (solver/energyAudit.H) over the steps so far, and the time of the
// state where it was reached; -1 for a phase that is not audited.
struct EnergyAuditMargins
{
    double solid = -1, solidTime = 0, fluid = -1, fluidTime = 0;
};

// Particles removed because they left the domain box, by ParticleKind.
struct RemovedParticles
{
    std::size_t byKind[numParticleKinds] = {};
    std::size_t total() const
    {
        std::size_t n = 0;
        for (std::size_t k : byKind) n += k;
        return n;
    }
    RemovedParticles& operator+=(const RemovedParticles& o)
    {
        for (int k = 0; k < numParticleKinds; ++k) byKind[k] += o.byKind[k];
        return *this;
    }
};

class ParticleEngine
{
public:
    virtual ~ParticleEngine() = default;

    virtual std::string backend() const = 0;   // "cpu" or "gpu"
    virtual std::string description() const = 0;  // "OpenMP, 2 threads" / "CUDA, NVIDIA H100 ..."
    virtual std::size_t particleCount() const = 0;
    virtual std::size_t deviceBytes() const = 0;

    // one step of the paper's Algorithm 1: first the particles outside the
    // domain box are removed (they never reach the neighbour grid), then the
    // state is advanced, then its health is checked (fault()). Health rule:
    // every position, velocity, density and pressure is finite, |v| <= 100 c
    // (c the fastest wave speed: the fluid's c0 or a solid's longitudinal wave
    // speed) and a fluid density lies in (0.5, 2) rho0 (rho0 of the fluid
    // material; the bounds are not applied without one); the kinetic energy
    // of the solid and of the fluid is at most 2 times the energy each was
    // given (solver/energyAudit.H). Box: the blockParticlesDict domain,
    // closed, widened by 1e-3 dp.
    virtual void step(double deltaT) = 0;
    // the time of the current state (for time-dependent loads, e.g. the ramp of
    // traction zones); step() advances it by deltaT. 0 unless set.
    virtual void setTime(double t) = 0;
    // with solid sub-cycling (SolidScheme::subCycling): the solid's sub-steps
    // in each half of the next steps (solidSubSteps()); ignored otherwise
    virtual void setSolidSubSteps(int perHalfStep) = 0;
    // the first unhealthy particle of the current state, if any (after a step
    // this is the result of the step's check: no extra device work)
    virtual std::optional<ParticleFault> fault() = 0;
    // particles removed for leaving the domain since the last call
    virtual RemovedParticles takeRemoved() = 0;
    // largest particle speed (from the same fused reduction as fault())
    virtual double maxSpeed() = 0;
    // largest fluid density (same reduction; 0 without fluid particles)
    virtual double maxFluidDensity() = 0;
    // how close each energy audit came to its bound so far
    virtual EnergyAuditMargins energyAuditMargins() const = 0;
    // copy the whole state to the host (for output)
    virtual void download(ParticleFields& host) = 0;
    // copy only the fields named (those that exist) to the host (for the in-loop samplers)
    virtual void download(ParticleFields& host, const std::vector<std::string>& names) = 0;

    virtual void enableTimings(bool on) = 0;
    virtual const StageTimings& timings() const = 0;
};

// device: "cpu", "gpu" or "auto" (the GPU when built with CUDA and one is present)
std::unique_ptr<ParticleEngine> makeEngine(const std::string& device, const SolverSettings& settings,
                                           const ParticleFields& initial);

// per-backend factories (engineHost.cpp, engineCuda.cu)
std::unique_ptr<ParticleEngine> makeHostEngine(const SolverSettings& settings, const ParticleFields& initial);
bool cudaEngineAvailable();
std::unique_ptr<ParticleEngine> makeCudaEngine(const SolverSettings& settings, const ParticleFields& initial);
}
