// The OpenMP instantiation of the particle engine, and the backend choice.
#include "sphCore/hostExec.H"
#include "sphEngine.H"

namespace sph
{
void StageTimings::add(const std::string& name, double s)
{
    for (std::size_t k = 0; k < names.size(); ++k)
        if (names[k] == name) { seconds[k] += s; return; }
    names.push_back(name);
    seconds.push_back(s);
}

std::unique_ptr<ParticleEngine> makeHostEngine(const SolverSettings& settings, const ParticleFields& initial)
{
    return std::make_unique<SphEngine<HostExec>>(settings, initial);
}

#ifndef SPH_HAVE_CUDA
bool cudaEngineAvailable() { return false; }
std::unique_ptr<ParticleEngine> makeCudaEngine(const SolverSettings&, const ParticleFields&)
{
    throw FatalError("No GPU backend", "this build has no CUDA backend (configure with nvcc and "
                     "SPH_ENABLE_CUDA=ON); use -device cpu");
}
#endif

std::unique_ptr<ParticleEngine> makeEngine(const std::string& device, const SolverSettings& settings,
                                           const ParticleFields& initial)
{
    if (device == "cpu") return makeHostEngine(settings, initial);
    if (device == "gpu")
    {
        if (!cudaEngineAvailable())
            throw FatalError("No GPU", "-device gpu was requested but "
#ifdef SPH_HAVE_CUDA
                             "no CUDA device is available"
#else
                             "this build has no CUDA backend"
#endif
            );
        return makeCudaEngine(settings, initial);
    }
    if (device == "auto")
        return cudaEngineAvailable() ? makeCudaEngine(settings, initial) : makeHostEngine(settings, initial);
    throw FatalError("Bad command line", "-device must be auto, cpu or gpu, not '" + device + "'");
}
}
