// blockParticles: builds the initial particles of a case from boxes of fluid,
// rigid walls and solids (system/blockParticlesDict), reports them, and writes
// <case>/0/particles.h5 and the case's ParaView index <case>/<case name>.xdmf.
#include "appCommon/application.H"
#include "caseIO/stateFile.H"
#include "caseIO/timeDirectories.H"
#include "caseIO/xdmfSeries.H"
#include "particleGeneration/caseSummary.H"
#include "particleGeneration/generateParticles.H"
#include "particleGeneration/readBlockParticlesDict.H"
#include <cstdio>
#include <filesystem>
#include <iostream>

using namespace sph;

namespace
{
std::string number(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

std::string joined(const std::vector<std::string>& words)
{
    std::string s;
    for (const std::string& w : words) s += (s.empty() ? "" : " ") + w;
    return s;
}

// Body table and traction ramps as string attributes of the state file:
//   bodies "column tank gate", bodyKinds "fluid wall solid", materials "water rubber",
//   tractionZone.<body>.<zone> "sx sy sz rampTime"
StateMetadata initialMetadata(const GeneratedCase& g)
{
    StateMetadata meta;
    std::vector<std::string> names, kinds;
    for (const BodyInfo& b : g.bodies)
    {
        names.push_back(b.name);
        kinds.push_back(particleKindName(b.kind));
        for (const TractionZoneInfo& t : b.traction)
            meta.attributes["tractionZone." + b.name + "." + t.name] =
                number(t.stress[0]) + " " + number(t.stress[1]) + " " + number(t.stress[2]) + " " + number(t.rampTime);
    }
    meta.attributes["bodies"] = joined(names);
    meta.attributes["bodyKinds"] = joined(kinds);
    meta.attributes["materials"] = joined(g.materials);
    meta.attributes["dp"] = number(g.dp);
    meta.attributes["h"] = number(g.h);
    meta.attributes["precision"] = sizeof(real) == 4 ? "single" : "double";
    return meta;
}

void run(const ArgList& args)
{
    const std::string& caseDir = args.caseDir();
    const BlockParticlesSpec spec = readBlockParticlesDict(caseDir);
    const GeneratedCase g = generateParticles(spec);

    std::printf("dp = %g m, h = %g m (hOverDp %g), gravity (%g %g %g) m/s^2\n\n", g.dp, g.h, spec.hOverDp,
                spec.gravity.x, spec.gravity.y, spec.gravity.z);
    for (int k = 0; k < 3; ++k)
        if (g.periodic & (1u << k))
            std::printf("Periodic along %c: period %g m (%.0f dp)\n\n", "xyz"[k], g.domain.max[k] - g.domain.min[k],
                        (g.domain.max[k] - g.domain.min[k]) / g.dp);
    std::cout << particleTables(g) << "\n";

    const DeviceMemoryEstimate mem = estimateDeviceMemory(g);
    std::printf("Estimated device memory: %.3g MiB\n"
                "    %zu particles x (%zu B of fields + %zu B of neighbour grid keys/indices, double-buffered)\n"
                "    + %zu cells of size 2h x %zu B (cell start/end); solver work arrays not included\n\n",
                mem.total() / 1048576.0, mem.particles, mem.fieldBytesPerParticle, mem.gridBytesPerParticle,
                mem.cells, mem.bytesPerCell);

    const StableTimeStep dt = stableTimeStep(spec, g);
    std::printf("Largest stable time step: %g s\n"
                "    acoustic   0.25 h/(c_max + |v|max) = %g s (c_max = %g m/s, |v|max = %g m/s)\n"
                "    viscous    0.125 h^2 rho/mu = %g s\n"
                "    body force 0.25 sqrt(h/|g|) = %g s\n\n",
                dt.limit(), dt.acoustic, dt.cMax, dt.maxSpeed, dt.viscous, dt.bodyForce);

    const std::string timeDir = caseDir + "/" + timeName(0);
    std::filesystem::create_directories(timeDir);
    const std::string statePath = stateFilePath(caseDir, timeName(0));
    writeState(statePath, g.particles, initialMetadata(g));
    const std::string xdmf = xdmfFileName(caseDir);
    writeXdmfSeries(caseDir, xdmf);
    std::cout << "Wrote " << statePath << " and " << caseDir << "/" << xdmf << "\n";
}
}

int main(int argc, char** argv)
{
    const AppInfo info{"blockParticles",
                       "builds the initial particles of a case from boxes of fluid, walls and solids",
                       {},
                       {"system/blockParticlesDict", "constant/physicalProperties",
                        "system/sphSchemes (hOverDp, optional)"}};
    return runApplication(info, argc, argv, run);
}
