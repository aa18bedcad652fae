// A slab under uniform in-plane shear stress sigma_xy = tau, filling the
// period of a domain periodic along x and y (or cut there): the scene of
// periodicSolidTest.cpp, run on either backend (tests/gpu has its twin).
#pragma once
#include "solidScene.H"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>

namespace sph::test
{
struct ShearedSlab
{
    static constexpr double dp = 0.01;
    static constexpr int nx = 6, ny = 5, nz = 4;  // periods of 6 dp along x and 5 dp along y
    Material material = solidMaterial(1e6, 0.3, 1000);  // c_L = 36.7 m/s

    double tau() const { return 0.01 * elastic(material).mu; }
    SymMat3T<double> S0() const { return SymMat3T<double>(0, 0, 0, tau(), 0, 0); }
    // the strain-rate velocity scale tau / (rho c_s)
    double velocityScale() const
    {
        return tau() / (material.rho0 * std::sqrt(elastic(material).mu / material.rho0));
    }

    SolverSettings settings(bool periodic) const
    {
        SolverSettings s = solidSettings(dp, material, Vec3T<double>(0, 0, -0.1), Vec3T<double>(nx * dp, ny * dp, 0.1));
        s.periodic = periodic ? 3u : 0u;
        return s;
    }
    ParticleFields initial(bool sheared) const
    {
        ParticleFields f = solidBlock(nx, ny, nz, dp, Vec3T<double>(0.5 * dp, 0.5 * dp, 0), material.rho0);
        f.add<real>(fieldName::deviatoricStress, 6);
        if (sheared)
            for (std::size_t i = 0; i < f.count(); ++i) setTensor(f, fieldName::deviatoricStress, i, S0());
        return f;
    }
    // `steps` half-CFL steps (100: 0.7 ms, a shear wave crosses the slab's
    // 6 dp about once) with the engine of make(settings, initial)
    template <class MakeEngine>
    ParticleFields run(MakeEngine make, bool periodic, int steps = 100) const
    {
        const SolverSettings s = settings(periodic);
        auto engine = make(s, initial(true));
        const double dt = 0.5 * solidTimeStep(s);
        for (int k = 0; k < steps; ++k) engine->step(dt);
        EXPECT_FALSE(engine->fault());
        return downloadById(*engine);
    }
    double largestStressChange(const ParticleFields& out) const
    {
        double d = 0;
        for (std::size_t i = 0; i < out.count(); ++i)
            d = std::max(d, frobenius(tensorAt(out, fieldName::deviatoricStress, i) - S0()));
        return d;
    }
};
}
