// probeHistory: time histories of fronts, material points, bodies and points
// of a case's written states (system/probeHistoryDict, src/sampling/probeHistory.H),
// with optional reference data, error metric and gnuplot PNG (-plot); with
// -functions, the same for the series the solver sampled in the time loop.
#include "appCommon/application.H"
#include "sampling/probeHistory.H"
#include <iostream>

using namespace sph;

int main(int argc, char** argv)
{
    const AppInfo info{"probeHistory",
                       "samples the written states of a case: fronts, particles, bodies, points",
                       {{"time", "ranges", "times to sample: 0.1:0.2, 0.1, :0.2, 0.1: (comma-separated list)"},
                        {"latestTime", "", "sample only the latest time"},
                        {"plot", "", "draw postProcessing/<name>/<name>.png with gnuplot"},
                        {"functions", "", "collect the series of system/controlDict's functions (sampled by the "
                                          "solver in the time loop; restarts concatenated) instead of sampling "
                                          "written states"}},
                       {probeHistoryDictName}};
    return runApplication(info, argc, argv, [](const ArgList& args) {
        ProbeHistoryOptions options;
        options.caseDir = args.caseDir();
        if (args.found("time") || args.found("latestTime"))
            options.times = parseTimeSelection(args.get("time"), args.found("latestTime"));
        options.plot = args.found("plot");
        options.functions = args.found("functions");
        if (options.functions && (args.found("time") || args.found("latestTime")))
            throw FatalError("Bad option", "-functions collects the in-loop series as sampled; -time and "
                             "-latestTime do not apply");
        runProbeHistory(options, std::cout);
    });
}
