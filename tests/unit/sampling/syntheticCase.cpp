#include "syntheticCase.H"
#include <cmath>
#include "caseIO/timeDirectories.H"
#include <filesystem>
#include <fstream>
#include <sstream>

namespace sph::test
{
StateMetadata syntheticMetadata(double time)
{
    StateMetadata meta;
    meta.time = time;
    meta.attributes["bodies"] = "column gate";
    meta.attributes["bodyKinds"] = "fluid solid";
    meta.attributes["dp"] = "0.01";
    meta.attributes["h"] = "0.013";
    return meta;
}

ParticleFields makeFields(const std::vector<Particle>& ps)
{
    const std::size_t n = ps.size();
    ParticleFields f(n);
    real* x = f.add<real>(fieldName::position, 3);
    real* v = f.add<real>(fieldName::velocity, 3);
    real* p = f.add<real>(fieldName::pressure);
    real* rho = f.add<real>(fieldName::density);
    real* m = f.add<real>(fieldName::mass);
    std::int8_t* kind = f.add<std::int8_t>(fieldName::kind);
    std::int32_t* body = f.add<std::int32_t>(fieldName::body);
    std::int64_t* id = f.add<std::int64_t>(fieldName::id);
    for (std::size_t i = 0; i < n; ++i)
    {
        for (int k = 0; k < 3; ++k)
        {
            x[k * n + i] = real(ps[i].x[k]);
            v[k * n + i] = real(ps[i].v[k]);
        }
        p[i] = real(ps[i].pressure);
        rho[i] = real(ps[i].density);
        m[i] = real(ps[i].mass);
        kind[i] = std::int8_t(ps[i].kind);
        body[i] = ps[i].body;
        id[i] = ps[i].id;
    }
    return f;
}

ParticleFields withDamage(const std::vector<Particle>& ps, const std::function<double(const Particle&)>& damageOf)
{
    ParticleFields f = makeFields(ps);
    real* d = f.add<real>("damage");
    for (std::size_t i = 0; i < ps.size(); ++i) d[i] = real(damageOf(ps[i]));
    return f;
}

void writeTime(const ScratchDirectory& dir, double t, const ParticleFields& fields, const StateMetadata& meta)
{
    std::filesystem::create_directories(dir.path() / timeName(t));
    writeState(stateFilePath(dir.str(), timeName(t)), fields, meta);
}

void writeTime(const ScratchDirectory& dir, double t, const std::vector<Particle>& particles)
{
    writeTime(dir, t, makeFields(particles), syntheticMetadata(t));
}

std::vector<Particle> lattice(std::array<double, 3> o, int nx, int ny, int nz, double dp, ParticleKind kind, int body,
                              std::int64_t firstId)
{
    std::vector<Particle> ps;
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j)
            for (int k = 0; k < nz; ++k)
            {
                Particle p;
                p.x = {o[0] + i * dp, o[1] + j * dp, o[2] + k * dp};
                p.kind = kind;
                p.body = body;
                p.id = firstId++;
                ps.push_back(p);
            }
    return ps;
}

void writeFile(const ScratchDirectory& dir, const std::string& relative, const std::string& text)
{
    const std::filesystem::path p = dir.path() / relative;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
}

std::string readFile(const std::string& path)
{
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}
std::vector<std::vector<std::size_t>> partnersWithin(const std::vector<Particle>& particles, double radius,
                                                     double periodX)
{
    std::vector<std::vector<std::size_t>> partners(particles.size());
    for (std::size_t s = 0; s < particles.size(); ++s)
        for (std::size_t t = 0; t < particles.size(); ++t)
        {
            double d2 = 0;
            for (int k = 0; k < 3; ++k)
            {
                double d = particles[s].x[k] - particles[t].x[k];
                if (k == 0 && periodX > 0) d -= periodX * std::round(d / periodX);
                d2 += d * d;
            }
            if (t != s && std::sqrt(d2) <= radius * (1 + 1e-6)) partners[s].push_back(t);
        }
    return partners;
}

CrackSampleReport crackSampleOf(const ScratchDirectory& dir, std::string* log)
{
    CrackSampleOptions o;
    o.caseDir = dir.str();
    std::ostringstream os;
    CrackSampleReport r = runCrackSample(o, os);
    if (log) *log = os.str();
    return r;
}
}
