// A hand-made coupled scene for engine tests: a block of water (6^3
// particles, dp = 1 cm) thrown at +1 m/s at a block of structure particles
// (6^3, twice as dense) half a spacing away, no gravity, no walls; and its
// settings, with the structure's own forces off (E = 1 Pa, no artificial
// viscosity, pressure or hourglass control) unless a test turns them on.
// Used by couplingEngineTest.cpp (CPU) and tests/gpu/cpuGpuAgreementTest.cu.
#pragma once
#include "solidScene.H"

namespace sph::test::coupling
{
constexpr double dp = 0.01, rhoWater = 1000, rhoStructure = 2000, c0 = 20, approach = 1.0;
constexpr int side = 6;

// water in x in [0, 6 dp), the structure in x in [6.5 dp, 12.5 dp): half a
// spacing apart, so the two meet at once; the water moves towards +x
inline ParticleFields waterAndStructure()
{
    const ParticleFields water = solidBlock(side, side, side, dp, Vec3T<double>(0, 0, 0), rhoWater);
    const ParticleFields structure = solidBlock(side, side, side, dp, Vec3T<double>(side * dp + 0.5 * dp, 0, 0),
                                                rhoStructure);
    const std::size_t nw = water.count(), n = nw + structure.count();
    ParticleFields f = solidBlock(2 * side, side, side, dp, Vec3T<double>(0, 0, 0), rhoWater);  // n particles
    for (std::size_t i = 0; i < n; ++i)
    {
        const bool isWater = i < nw;
        const ParticleFields& src = isWater ? water : structure;
        const std::size_t k = isWater ? i : i - nw;
        const Vec3T<double> x = vectorAt(src, fieldName::position, k);
        real* pos = f.get<real>(fieldName::position);
        pos[i] = real(x.x);
        pos[n + i] = real(x.y);
        pos[2 * n + i] = real(x.z);
        f.get<real>(fieldName::density)[i] = real(isWater ? rhoWater : rhoStructure);
        f.get<real>(fieldName::mass)[i] = real((isWater ? rhoWater : rhoStructure) * dp * dp * dp);
        f.get<std::int8_t>(fieldName::kind)[i] = std::int8_t(isWater ? ParticleKind::fluid : ParticleKind::solid);
        f.get<std::int32_t>(fieldName::material)[i] = isWater ? 0 : 1;
        f.get<std::int32_t>(fieldName::body)[i] = isWater ? 0 : 1;
        f.get<std::int64_t>(fieldName::id)[i] = std::int64_t(i);
        setVelocity(f, i, Vec3T<double>(isWater ? approach : 0, 0, 0));
    }
    return f;
}

inline SolverSettings coupledSettings()
{
    Material water;
    water.name = "water";
    water.isFluid = true;
    water.rho0 = rhoWater;
    water.c0 = c0;
    water.mu = 1e-3;
    SolverSettings s;
    s.dp = dp;
    s.hOverDp = 1.3;
    s.domainMin = Vec3T<double>(-0.1, -0.1, -0.1);
    s.domainMax = Vec3T<double>(0.25, 0.15, 0.15);
    s.materials = {water, solidMaterial(1.0, 0.0, rhoStructure)};
    s.fluidMaterial = 0;
    s.solid.beta1 = s.solid.beta2 = 0;
    s.solid.gamma = 0;
    s.solid.hourglassAlpha = 0;
    return s;
}

// momenta of the water and of the structure, the sum of the structure's
// fluidForce field and its largest |S|
struct PhaseSplit
{
    Momenta water, structure;
    Vec3T<double> fluidForce;
    double maxStress = 0;
};

inline PhaseSplit splitByPhase(const ParticleFields& f)
{
    PhaseSplit r;
    const std::int8_t* kind = f.get<std::int8_t>(fieldName::kind);
    for (std::size_t i = 0; i < f.count(); ++i)
    {
        const double m = f.get<real>(fieldName::mass)[i];
        const Vec3T<double> v = vectorAt(f, fieldName::velocity, i);
        const bool solid = kind[i] == std::int8_t(ParticleKind::solid);
        Momenta& target = solid ? r.structure : r.water;
        target.mass += m;
        target.linear += v * m;
        target.momentumScale += m * norm(v);
        if (!solid) continue;
        if (f.has(fieldName::fluidForce)) r.fluidForce += vectorAt(f, fieldName::fluidForce, i);
        if (f.has(fieldName::deviatoricStress))
            r.maxStress = std::max(r.maxStress, frobenius(tensorAt(f, fieldName::deviatoricStress, i)));
    }
    return r;
}
}
