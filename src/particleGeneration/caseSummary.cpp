#include "caseSummary.H"
#include "fluid/timeStepLimits.H"
#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace sph
{
DeviceMemoryEstimate estimateDeviceMemory(const GeneratedCase& g)
{
    DeviceMemoryEstimate m;
    m.particles = g.particles.count();
    for (const FieldArray& f : g.particles.fields()) m.fieldBytesPerParticle += f.components * fieldTypeSize(f.type);
    m.cells = 1;
    for (int k = 0; k < 3; ++k)
        m.cells *= std::size_t(std::max(1.0, std::ceil((g.domain.max[k] - g.domain.min[k]) / (2 * g.h))));
    return m;
}

double StableTimeStep::limit() const { return std::min({acoustic, viscous, bodyForce}); }

StableTimeStep stableTimeStep(const BlockParticlesSpec& spec, const GeneratedCase& g)
{
    using Limits = TimeStepLimitsT<double>;
    StableTimeStep s;
    s.viscous = INFINITY;
    for (const BodyInfo& b : g.bodies)
    {
        s.maxSpeed = std::max(s.maxSpeed, b.maxInitialSpeed);
        const MaterialSpec& m = spec.materials[b.material];
        if (m.type == MaterialType::fluid)
        {
            s.cMax = std::max(s.cMax, m.c0);
            s.viscous = std::min(s.viscous, Limits::compute(g.h, m.c0, 0, m.mu, m.rho0, 0).viscous);
        }
        else if (m.E > 0)
            s.cMax = std::max(s.cMax, std::sqrt(m.E * (1 - m.nu) / ((1 + m.nu) * (1 - 2 * m.nu) * m.rho0)));
    }
    s.acoustic = s.cMax > 0 ? Limits::compute(g.h, s.cMax, s.maxSpeed, 0, 1, 0).acoustic : INFINITY;
    s.bodyForce = Limits::compute(g.h, 1, 0, 0, 1, norm(spec.gravity)).bodyForce;
    return s;
}

namespace
{
void line(std::string& out, const char* fmt, ...) __attribute__((format(printf, 2, 3)));
void line(std::string& out, const char* fmt, ...)
{
    char buf[512];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(buf, sizeof buf, fmt, args);
    va_end(args);
    out += buf;
    out += '\n';
}
}

std::string particleTables(const GeneratedCase& g)
{
    std::string out;
    std::size_t perKind[numParticleKinds] = {};
    for (const BodyInfo& b : g.bodies) perKind[int(b.kind)] += b.particles;
    line(out, "Particles per kind");
    line(out, "    %-8s %12s", "kind", "particles");
    for (int k = 0; k < numParticleKinds; ++k)
        line(out, "    %-8s %12zu", particleKindName(ParticleKind(k)), perKind[k]);
    line(out, "    %-8s %12zu", "total", g.particles.count());
    line(out, "%s", "");
    line(out, "Bodies");
    line(out, "    %4s  %-16s %-6s %-12s %12s %14s %8s", "body", "name", "kind", "material", "particles",
         "outsideDomain", "clamped");
    for (std::size_t b = 0; b < g.bodies.size(); ++b)
    {
        const BodyInfo& i = g.bodies[b];
        line(out, "    %4zu  %-16s %-6s %-12s %12zu %14zu %8zu", b, i.name.c_str(), particleKindName(i.kind),
             g.materials[i.material].c_str(), i.particles, i.removedOutsideDomain, i.clamped);
        for (const TractionZoneInfo& t : i.traction)
            line(out, "          traction zone %-12s %8zu particles, stress (%g %g %g) Pa, rampTime %g s",
                 t.name.c_str(), t.particles, t.stress[0], t.stress[1], t.stress[2], t.rampTime);
        if (!i.initialVelocity.empty())
            line(out, "          initial velocity %s; max |v| %g m/s (clamped particles at rest)",
                 i.initialVelocity.c_str(), i.maxInitialSpeed);
    }
    if (!g.voids.empty())
    {
        line(out, "%s", "");
        line(out, "Voids");
        for (const VoidInfo& v : g.voids) line(out, "    %-16s removed %zu particles", v.name.c_str(), v.removed);
    }
    if (!g.probes.empty())
    {
        line(out, "%s", "");
        line(out, "Probes (nearest particle of the body, tagged tagProbe)");
        for (const ProbeInfo& p : g.probes)
            line(out, "    %-16s body %-12s id %lld at (%g %g %g), %g m from (%g %g %g)", p.name.c_str(),
                 g.bodies[p.body].name.c_str(), (long long)p.particleId, p.position.x, p.position.y, p.position.z,
                 p.distance, p.requested.x, p.requested.y, p.requested.z);
    }
    for (const std::string& w : g.warnings) line(out, "\n--> Warning: %s", w.c_str());
    return out;
}
}
