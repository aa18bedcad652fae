// probeHistory: time histories of fronts, material points, bodies and points
// of a case's written states (system/probeHistoryDict, src/sampling/probeHistory.H),
// with optional reference data, error metric and gnuplot PNG (-plot).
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
                        {"plot", "", "draw postProcessing/<name>/<name>.png with gnuplot"}},
                       {probeHistoryDictName}};
    return runApplication(info, argc, argv, [](const ArgList& args) {
        ProbeHistoryOptions options;
        options.caseDir = args.caseDir();
        if (args.found("time") || args.found("latestTime"))
            options.times = parseTimeSelection(args.get("time"), args.found("latestTime"));
        options.plot = args.found("plot");
        runProbeHistory(options, std::cout);
    });
}
