// crackSample: per written time, the fracture state of the solids (damaged
// particles, damaged fraction, broken springs) of a case and, with the crack
// sub-dictionary, the crack tips, branches, crack length and tip speed, with
// the initiation and branching times and the largest tip speed in
// crackSample.summary; the fragments and the crack surface (ParaView .vtp
// series, crack area) of the states with spring fields; with path, the crack
// path projected on a plane and its distance to a reference polyline
// (system/crackSampleDict, src/sampling/crackSample.H, crackTips.H,
// crackSurface.H and crackPath.H).
#include "appCommon/application.H"
#include "sampling/crackSample.H"
#include <iostream>

using namespace sph;

int main(int argc, char** argv)
{
    const AppInfo info{"crackSample",
                       "reports per written time the damage and broken pseudo-springs of the solids and, with "
                       "crack { origin; direction; branchAxis; }, the crack tips, branches, tip speed, initiation "
                       "and branching times; the fragments, the crack surface for ParaView "
                       "(postProcessing/crackSample/<time>/surface/crackSurface.pvd) and its area; with "
                       "path { plane xy; reference { file ..; xColumn x; yColumn y; } }, the crack path and its "
                       "distances to the reference",
                       {{"time", "ranges", "times to sample: 0.1:0.2, 0.1, :0.2, 0.1: (comma-separated list)"},
                        {"latestTime", "", "sample only the latest time"},
                        {"plot", "", "draw with gnuplot postProcessing/crackSample/crackSample.png (tip speed "
                                     "against time, rayleighSpeed as a line; with crack) and crackPath.png (the "
                                     "crack path on the plane, the reference; with path)"}},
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
