// Free fall of fluid particles above fixed walls, compared with the analytic
// trajectory x(t) = x0 + v0 t + g t^2/2 (Algorithm 1 integrates a constant
// acceleration exactly). Written once; run by the CPU and the GPU tests.
// With periodicX the domain is periodic along x with the period [0, 0.9]:
// the water drifting at 0.3 m/s from x <= 0.853 crosses x = 0.9 and comes
// back at x = 0.
#pragma once
#include "../sphCore/coreParticleFields.H"
#include "solver/particleEngine.H"
#include "sphCore/particleKind.H"
#include <cmath>
#include <functional>

namespace sph::test
{
struct FreeFallResult
{
    double maxPositionError = 0;  // relative to the distance fallen
    double maxVelocityError = 0;  // relative to |g| t
    double maxWallMotion = 0;
    std::size_t wrapped = 0;      // fluid particles whose analytic x left the period
};

inline ParticleFields freeFallParticles(std::size_t nFluid, std::size_t nWall)
{
    const std::size_t n = nFluid + nWall;
    ParticleFields f = coreParticleFields(n);
    real* p = f.get<real>(fieldName::position);
    real* v = f.get<real>(fieldName::velocity);
    real* rho = f.get<real>(fieldName::density);
    real* m = f.get<real>(fieldName::mass);
    std::int8_t* kind = f.get<std::int8_t>(fieldName::kind);
    std::int64_t* id = f.get<std::int64_t>(fieldName::id);
    for (std::size_t i = 0; i < n; ++i)
    {
        const bool fluid = i < nFluid;
        p[i] = real(0.1 + 0.8 * double(i % 17) / 17);
        p[n + i] = real(0.1 + 0.8 * double((i / 17) % 13) / 13);
        p[2 * n + i] = fluid ? real(0.5 + 0.4 * double(i % 7) / 7) : real(0.05);
        v[i] = fluid ? real(0.3) : real(0);
        v[2 * n + i] = fluid ? real(0.5) : real(0);
        rho[i] = 1000;
        m[i] = 1;
        kind[i] = std::int8_t(fluid ? ParticleKind::fluid : ParticleKind::wall);
        id[i] = std::int64_t(i);
    }
    return f;
}

inline FreeFallResult runFreeFall(
    const std::function<std::unique_ptr<ParticleEngine>(const SolverSettings&, const ParticleFields&)>& make,
    bool periodicX = false)
{
    constexpr double period = 0.9;
    SolverSettings s;
    s.dp = 0.02;
    s.gravity = Vec3T<double>(0, 0, -9.81);
    s.domainMin = Vec3T<double>(periodicX ? 0 : -1, -1, -2);
    s.domainMax = Vec3T<double>(periodicX ? period : 2, 2, 2);
    s.periodic = periodicX ? 1u : 0u;
    s.fluidModel = FluidModel::freeFall;
    const ParticleFields initial = freeFallParticles(300, 100);
    auto engine = make(s, initial);
    const double dt = 1e-3;
    const int steps = 200;
    for (int k = 0; k < steps; ++k) engine->step(dt);
    const double t = dt * steps;
    ParticleFields out;
    engine->download(out);
    const std::size_t n = out.count();
    const real* p = out.get<real>(fieldName::position);
    const real* v = out.get<real>(fieldName::velocity);
    const std::int64_t* id = out.get<std::int64_t>(fieldName::id);
    const real* p0 = initial.get<real>(fieldName::position);
    const real* v0 = initial.get<real>(fieldName::velocity);
    const double fallen = 0.5 * 9.81 * t * t;
    FreeFallResult r;
    for (std::size_t k = 0; k < n; ++k)
    {
        const std::size_t i = std::size_t(id[k]);
        const bool fluid = initial.get<std::int8_t>(fieldName::kind)[i] == std::int8_t(ParticleKind::fluid);
        const double g[3] = {0, 0, fluid ? -9.81 : 0.0};
        for (int c = 0; c < 3; ++c)
        {
            const double xa = double(p0[c * n + i]) + double(v0[c * n + i]) * t + 0.5 * g[c] * t * t;
            const double va = double(v0[c * n + i]) + g[c] * t;
            double dx = double(p[c * n + k]) - xa;
            if (periodicX && c == 0)
            {
                r.wrapped += fluid && xa >= period;
                dx -= period * std::round(dx / period);  // the image of the analytic position in the period
            }
            const double ex = std::abs(dx), ev = std::abs(double(v[c * n + k]) - va);
            if (fluid)
            {
                r.maxPositionError = std::max(r.maxPositionError, ex / fallen);
                r.maxVelocityError = std::max(r.maxVelocityError, ev / (9.81 * t));
            }
            else r.maxWallMotion = std::max(r.maxWallMotion, ex + ev);
        }
    }
    return r;
}
}
