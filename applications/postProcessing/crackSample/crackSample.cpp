// crackSample: per written time, the fracture state of the solids (damaged
// particles, damaged fraction, broken springs) of a case and, with the crack
// sub-dictionary, the crack tips, branches, crack length and tip speed, with
// the initiation and branching times and the largest tip speed in
// crackSample.summary (system/crackSampleDict, src/sampling/crackSample.H and
// src/sampling/crackTips.H).
#include "appCommon/application.H"
#include "sampling/crackSample.H"
#include <iostream>

using namespace sph;

int main(int argc, char** argv)
{
    const AppInfo info{"crackSample",
                       "reports per written time the damage and broken pseudo-springs of the solids and, with "
                       "crack { origin; direction; branchAxis; }, the crack tips, branches, tip speed, initiation "
                       "and branching times",
                       {{"time", "ranges", "times to sample: 0.1:0.2, 0.1, :0.2, 0.1: (comma-separated list)"},
                        {"latestTime", "", "sample only the latest time"},
                        {"plot", "", "draw postProcessing/crackSample/crackSample.png (tip speed against time, "
                                     "rayleighSpeed as a line) with gnuplot; needs crack"}},
                       {crackSampleDictName}};
    return runApplication(info, argc, argv, [](const ArgList& args) {
        CrackSampleOptions options;
        options.caseDir = args.caseDir();
        if (args.found("time") || args.found("latestTime"))
            options.times = parseTimeSelection(args.get("time"), args.found("latestTime"));
        options.plot = args.found("plot");
        runCrackSample(options, std::cout);
    });
}
