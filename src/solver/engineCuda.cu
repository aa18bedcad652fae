// The CUDA instantiation of the particle engine (same source as the CPU one).
#include "sphCore/cudaExec.cuh"
#include "sphEngine.H"

namespace sph
{
bool cudaEngineAvailable() { return CudaExec::available(); }

std::unique_ptr<ParticleEngine> makeCudaEngine(const SolverSettings& settings, const ParticleFields& initial)
{
    return std::make_unique<SphEngine<CudaExec>>(settings, initial);
}
}
