// sphFsiFoam: the SPH fluid-structure solver (CUDA, with an OpenMP backend
// from the same source). Reads the case, advances the particles with the
// predictor-corrector of the paper's Algorithm 1, writes per controlDict.
#include "appCommon/application.H"
#include "solver/solverRun.H"
#include "sphCore/fatalError.H"

int main(int argc, char** argv)
{
    const sph::AppInfo info{
        "sphFsiFoam",
        "SPH fluid-structure interaction solver (WCSPH water, generalized walls)",
        {{"device", "auto|cpu|gpu", "backend (default auto: the GPU when built with CUDA and one is present)"},
         {"benchmark", "N", "run N steps without output and report particle-steps/s and stage shares"}},
        {"system/controlDict", "system/sphSchemes", "system/blockParticlesDict (dp, domain)",
         "constant/physicalProperties", "<latest or start time>/particles.h5"}};
    return sph::runApplication(info, argc, argv, [](const sph::ArgList& args) {
        sph::SolverOptions o;
        o.caseDir = args.caseDir();
        o.device = args.get("device", "auto");
        const double steps = args.getNumber("benchmark", 0);
        if (args.found("benchmark") && (steps < 1 || steps != double(long(steps))))
            throw sph::FatalError("Bad command line", "-benchmark needs a whole number of steps > 0, not '" +
                                                          args.get("benchmark") + "'");
        o.benchmarkSteps = long(steps);
        sph::runSolver(o);
    });
}
