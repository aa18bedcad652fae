// The host side of sphFsiFoam: case set-up, the time loop, output, restart,
// signals and the benchmark mode. Physics lives in the engine (sphEngine.H).
#pragma once
#include <string>

namespace sph
{
struct SolverOptions
{
    std::string caseDir = ".";
    std::string device = "auto";  // auto | cpu | gpu
    long benchmarkSteps = 0;      // > 0: run that many steps without output and report speed
};

void runSolver(const SolverOptions& options);
}
