// crackSample: per written time, the fracture state of the solids (damaged
// particles, damaged fraction, broken springs) of a case
// (system/crackSampleDict, src/sampling/crackSample.H).
#include "appCommon/application.H"
#include "sampling/crackSample.H"
#include <iostream>

using namespace sph;

int main(int argc, char** argv)
{
    const AppInfo info{"crackSample",
                       "reports the damage and broken pseudo-springs of the solids per written time",
                       {{"time", "ranges", "times to sample: 0.1:0.2, 0.1, :0.2, 0.1: (comma-separated list)"},
                        {"latestTime", "", "sample only the latest time"}},
                       {crackSampleDictName}};
    return runApplication(info, argc, argv, [](const ArgList& args) {
        CrackSampleOptions options;
        options.caseDir = args.caseDir();
        if (args.found("time") || args.found("latestTime"))
            options.times = parseTimeSelection(args.get("time"), args.found("latestTime"));
        runCrackSample(options, std::cout);
    });
}
