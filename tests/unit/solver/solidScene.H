// Hand-made solid-only scenes for engine tests: a simple-cubic lattice block
// of solid particles (body 0, one solid material), the settings of a
// solid-only case, and host-side measures of a downloaded state (by id, since
// the engine re-sorts the particles every step).
#pragma once
#include "../sphCore/coreParticleFields.H"
#include "solid/elasticMaterial.H"
#include "solver/particleEngine.H"
#include "sphCore/mat3.H"
#include "sphCore/particleKind.H"
#include <algorithm>
#include <cstring>
#include <numeric>
#include <vector>

namespace sph::test
{
inline Material solidMaterial(double E, double nu, double rho0, double failureStrain = 0)
{
    Material m;
    m.name = "solid";
    m.isFluid = false;
    m.E = E;
    m.nu = nu;
    m.rho0 = rho0;
    m.failureStrain = failureStrain;
    return m;
}

// a solid-only case (no fluid material, no gravity) with the default solid
// scheme (pseudo-springs of 1.8 dp, beta1 = beta2 = 1.5, gamma = 0.25)
inline SolverSettings solidSettings(double dp, const Material& m, Vec3T<double> lo, Vec3T<double> hi)
{
    SolverSettings s;
    s.dp = dp;
    s.hOverDp = 1.5;
    s.domainMin = lo;
    s.domainMax = hi;
    s.materials = {m};
    return s;
}

// the acoustic step of the solver, 0.25 h / c_L (solverRun.cpp)
inline double solidTimeStep(const SolverSettings& s) { return 0.25 * s.h() / s.maxSolidWaveSpeed(); }

inline ElasticMaterial elastic(const Material& m)
{
    return ElasticMaterial::from(real(m.E), real(m.nu), real(m.rho0));
}

// nx*ny*nz solid particles at origin + dp*(i, j, k), id = (i*ny + j)*nz + k,
// at rest with rho = rho0 and m = rho0 dp^3 (material 0, body 0, no tag)
inline ParticleFields solidBlock(int nx, int ny, int nz, double dp, Vec3T<double> origin, double rho0)
{
    const std::size_t n = std::size_t(nx) * std::size_t(ny) * std::size_t(nz);
    ParticleFields f = coreParticleFields(n);
    f.add<std::int32_t>(fieldName::material);
    real* x = f.get<real>(fieldName::position);
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j)
            for (int k = 0; k < nz; ++k)
            {
                const std::size_t p = (std::size_t(i) * std::size_t(ny) + std::size_t(j)) * std::size_t(nz) + std::size_t(k);
                x[p] = real(origin.x + dp * i);
                x[n + p] = real(origin.y + dp * j);
                x[2 * n + p] = real(origin.z + dp * k);
                f.get<real>(fieldName::density)[p] = real(rho0);
                f.get<real>(fieldName::mass)[p] = real(rho0 * dp * dp * dp);
                f.get<std::int8_t>(fieldName::kind)[p] = std::int8_t(ParticleKind::solid);
                f.get<std::int64_t>(fieldName::id)[p] = std::int64_t(p);
            }
    return f;
}

inline Vec3T<double> cross(const Vec3T<double>& a, const Vec3T<double>& b)
{
    return Vec3T<double>(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

inline Vec3T<double> vectorAt(const ParticleFields& f, const char* name, std::size_t i)
{
    const real* a = f.get<real>(name);
    const std::size_t n = f.count();
    return Vec3T<double>(a[i], a[n + i], a[2 * n + i]);
}

inline void setVelocity(ParticleFields& f, std::size_t i, const Vec3T<double>& v)
{
    real* a = f.get<real>(fieldName::velocity);
    const std::size_t n = f.count();
    a[i] = real(v.x);
    a[n + i] = real(v.y);
    a[2 * n + i] = real(v.z);
}

// the symmetric tensor field (xx yy zz xy yz xz) of particle i
inline SymMat3T<double> tensorAt(const ParticleFields& f, const char* name, std::size_t i)
{
    const real* a = f.get<real>(name);
    const std::size_t n = f.count();
    return SymMat3T<double>(a[i], a[n + i], a[2 * n + i], a[3 * n + i], a[4 * n + i], a[5 * n + i]);
}

inline void setTensor(ParticleFields& f, const char* name, std::size_t i, const SymMat3T<double>& S)
{
    real* a = f.get<real>(name);
    const std::size_t n = f.count();
    const double c[6] = {S.xx, S.yy, S.zz, S.xy, S.yz, S.xz};
    for (int k = 0; k < 6; ++k) a[std::size_t(k) * n + i] = real(c[k]);
}

// the state with the particles in id order (every field permuted alike)
inline ParticleFields sortedById(const ParticleFields& f)
{
    const std::size_t n = f.count();
    const std::int64_t* id = f.get<std::int64_t>(fieldName::id);
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return id[a] < id[b]; });
    ParticleFields out(n);
    for (const FieldArray& a : f.fields())
    {
        FieldArray& b = out.addRaw(a.name, a.type, a.components);
        const std::size_t size = fieldTypeSize(a.type);
        for (int c = 0; c < a.components; ++c)
            for (std::size_t k = 0; k < n; ++k)
                std::memcpy(&b.bytes[(std::size_t(c) * n + k) * size], &a.bytes[(std::size_t(c) * n + order[k]) * size],
                            size);
    }
    return out;
}

struct Momenta
{
    double mass = 0;
    Vec3T<double> linear, angular;  // sum m v, sum m (x - centre) x v
    double momentumScale = 0;       // sum m |v|
};

inline Momenta momenta(const ParticleFields& f, Vec3T<double> centre = {})
{
    Momenta r;
    for (std::size_t i = 0; i < f.count(); ++i)
    {
        const double m = f.get<real>(fieldName::mass)[i];
        const Vec3T<double> x = vectorAt(f, fieldName::position, i) - centre, v = vectorAt(f, fieldName::velocity, i);
        r.mass += m;
        r.linear += v * m;
        r.angular += cross(x, v) * m;
        r.momentumScale += m * norm(v);
    }
    return r;
}

inline double frobenius(const SymMat3T<double>& S) { return std::sqrt(doubleDot(S, S)); }

inline std::unique_ptr<ParticleEngine> runSteps(const SolverSettings& s, const ParticleFields& initial, double dt,
                                                int steps)
{
    auto engine = makeHostEngine(s, initial);
    for (int k = 0; k < steps; ++k) engine->step(dt);
    return engine;
}

inline ParticleFields downloadById(ParticleEngine& engine)
{
    ParticleFields out;
    engine.download(out);
    return sortedById(out);
}
}
