// The particle engine: owns the device state of one case and advances it by
// one predictor-corrector step at a time. The host driver (solverRun.cpp)
// sees only this interface; SphEngine<Exec> implements it once for both
// backends (HostExec in engineHost.cpp, CudaExec in engineCuda.cu).
#pragma once
#include "solverSettings.H"
#include "sphCore/particleFields.H"
#include <memory>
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

class ParticleEngine
{
public:
    virtual ~ParticleEngine() = default;

    virtual std::string backend() const = 0;   // "cpu" or "gpu"
    virtual std::string description() const = 0;  // "OpenMP, 2 threads" / "CUDA, NVIDIA H100 ..."
    virtual std::size_t particleCount() const = 0;
    virtual std::size_t deviceBytes() const = 0;

    // one step of the paper's Algorithm 1
    virtual void step(double deltaT) = 0;
    // largest particle speed (a small device reduction)
    virtual double maxSpeed() = 0;
    // copy the whole state to the host (for output)
    virtual void download(ParticleFields& host) = 0;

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
