// Engine-level tests of the pseudo-spring solid (paper section 3) on the CPU
// backend: hand-made lattices of solid particles run through
// ParticleEngine::step, checked against physics (rigid motion, objectivity,
// conservation, uniaxial elasticity, brittle spring failure, restart, and a
// solid-only case running no fluid stage).
#include "solidScene.H"
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <random>

using namespace sph;
using namespace sph::test;

namespace
{
const Material rubber = solidMaterial(1e6, 0.3, 1000);  // c_L = 36.7 m/s, mu = 3.85e5 Pa
constexpr double dp = 0.01;
// relative round-off a quantity of the order of a strain picks up in 200
// steps of the working precision (FP32: absolute positions of ~0.03 m carry
// ~2e-9 m, i.e. 2e-7 dp, of rounding per step)
constexpr double roundOff = sizeof(real) == 4 ? 1e-5 : 1e-12;

// n^3 lattice centred at the origin
ParticleFields centredCube(int n, double rho0)
{
    const double o = -0.5 * dp * (n - 1);
    return solidBlock(n, n, n, dp, Vec3T<double>(o, o, o), rho0);
}

SolverSettings cubeSettings(const Material& m)
{
    return solidSettings(dp, m, Vec3T<double>(-0.3, -0.3, -0.3), Vec3T<double>(0.3, 0.3, 0.3));
}

// v = omega e_z x x (about the origin, the centre of centredCube)
void setRigidRotation(ParticleFields& f, double omega)
{
    for (std::size_t i = 0; i < f.count(); ++i)
    {
        const Vec3T<double> x = vectorAt(f, fieldName::position, i);
        setVelocity(f, i, cross(Vec3T<double>(0, 0, omega), x));
    }
}

// R = rotation by theta about z
SymMat3T<double> rotatedAboutZ(const SymMat3T<double>& S, double theta)
{
    const double c = std::cos(theta), s = std::sin(theta);
    const Mat3T<double> R(c, -s, 0, s, c, 0, 0, 0, 1);
    const Mat3T<double> M = R * toMat3(S) * transpose(R);
    return symmetricPart(M);
}
}

// 1a. Translation: no velocity gradient, so no rates: v stays v0, no stress,
// no density change, no spring breaks, up to the round-off of the absolute
// positions (observed, FP32: |S| 2.8e-6 E, |v - v0| 5.7e-7 c_L; these come
// from the hourglass control, which sees x_j - x_i of rounded positions: with
// it off S and rho stay exact and v keeps its initial value bit for bit).
TEST(SolidEngine, UniformTranslationKeepsVelocityAndCreatesNoStress)
{
    const Material m = solidMaterial(rubber.E, rubber.nu, rubber.rho0, 0.01);
    const SolverSettings s = cubeSettings(m);
    ParticleFields f = centredCube(6, m.rho0);
    const Vec3T<double> v0(0.5, -0.3, 0.2);
    for (std::size_t i = 0; i < f.count(); ++i) setVelocity(f, i, v0);
    const double dt = solidTimeStep(s);
    auto engine = runSteps(s, f, dt, 200);
    ASSERT_FALSE(engine->fault());
    const ParticleFields out = downloadById(*engine);
    double dv = 0, S = 0, dRho = 0, D = 0, dx = 0;
    for (std::size_t i = 0; i < out.count(); ++i)
    {
        dv = std::max(dv, norm(vectorAt(out, fieldName::velocity, i) - v0));
        S = std::max(S, frobenius(tensorAt(out, fieldName::deviatoricStress, i)));
        dRho = std::max(dRho, std::abs(double(out.get<real>(fieldName::density)[i]) - m.rho0));
        D = std::max(D, double(out.get<real>(fieldName::damage)[i]));
        const Vec3T<double> expected = vectorAt(f, fieldName::position, i) + v0 * (200 * dt);
        dx = std::max(dx, norm(vectorAt(out, fieldName::position, i) - expected));
        EXPECT_EQ(out.get<std::int32_t>(fieldName::brokenSpringMask)[i], 0) << "particle " << i;
    }
    std::printf("translation: max|v-v0| %.3g, max|S| %.3g Pa, max|rho-rho0| %.3g, max|x-x0-v0 t| %.3g m, max D %g\n",
                dv, S, dRho, dx, D);
    EXPECT_LT(dv, roundOff * elastic(m).longitudinalWaveSpeed());
    EXPECT_LT(S, roundOff * m.E);
    EXPECT_LT(dRho, roundOff * m.rho0);
    EXPECT_LT(dx, 10 * roundOff * dp);
    EXPECT_EQ(D, 0.0);
}

// 1b. Rigid rotation about z: the Jaumann rate (eq. 16) sees the spin only, so
// no stress is created by the rotation itself. A non-objective rate would give
// |S| ~ mu omega t; what remains is the centrifugal stretching of the free
// body (~ rho omega^2 R^2 = 30 Pa). Angular momentum about the centre is
// conserved. Observed (FP32): max|S| 7.4 Pa, max|p| 7.5 Pa = 1.9e-4 mu omega t,
// |dL|/|L| 3.8e-5.
TEST(SolidEngine, RigidRotationCreatesNoStressAndConservesAngularMomentum)
{
    const Material m = solidMaterial(rubber.E, rubber.nu, rubber.rho0, 0.01);
    const SolverSettings s = cubeSettings(m);
    ParticleFields f = centredCube(6, m.rho0);
    const double omega = 5;  // rim speed 0.18 m/s, 1% of the shear wave speed
    setRigidRotation(f, omega);
    const double dt = solidTimeStep(s);
    const int steps = 200;
    const Momenta before = momenta(f);
    auto engine = runSteps(s, f, dt, steps);
    ASSERT_FALSE(engine->fault());
    const ParticleFields out = downloadById(*engine);
    const Momenta after = momenta(out);
    const double mu = elastic(m).mu;
    const double nonObjective = mu * omega * dt * steps;  // |S| a rate without the spin terms would build
    double S = 0, p = 0, D = 0;
    for (std::size_t i = 0; i < out.count(); ++i)
    {
        S = std::max(S, frobenius(tensorAt(out, fieldName::deviatoricStress, i)));
        p = std::max(p, std::abs(double(out.get<real>(fieldName::pressure)[i])));
        D = std::max(D, double(out.get<real>(fieldName::damage)[i]));
    }
    const double dL = norm(after.angular - before.angular) / norm(before.angular);
    std::printf("rotation: theta %.3f rad, max|S| %.3g Pa, max|p| %.3g Pa, mu omega t %.3g Pa, "
                "|dL|/|L| %.3g, |P|/sum m|v| %.3g, max D %g\n",
                omega * dt * steps, S, p, nonObjective, dL, norm(after.linear) / after.momentumScale, D);
    EXPECT_LT(S, 1e-3 * nonObjective);
    EXPECT_LT(p, 1e-3 * nonObjective);
    EXPECT_LT(dL, 1e-3);
    EXPECT_EQ(D, 0.0);
}

// 2. Objectivity of a pre-stressed body. A uniform S0 in a free cube is not in
// equilibrium: its faces unload, and the unloading reaches the core (the
// central 4^3 particles, >= 6 dp from every face of a 16^3 cube) after a
// while: measured without rotation, the core's |S - S0| stays below 0.3% of
// |S0| (|p - p0| below 1.1% of p0, 2.6% with the rotation) for 0.7 ms = 14 half CFL steps. In that time the
// cube turns by theta = 0.15 rad. Before the unloading arrives the core
// rotates rigidly but, as any free rotating body, it also stretches radially
// (no centripetal stress yet, strain ~ theta^2/2 = 1%), which adds
// 2 mu dev(strain) to S. To see the rotation of S0 alone, the same rotation
// is run without pre-stress and subtracted: in the core both runs move alike
// (a uniform pre-stress exerts no force there), so the difference follows
// dS/dt = omega S - S omega alone, i.e. R S0 R^T (eq. 16), and p - p0 stays 0.
// Observed (FP32): max|dS - R S0 R^T| = 0.18% |S0| (|dS - S0| = 24.5%,
// |dS - R^T S0 R| = 48.7%: the rotation and its sense are resolved; without
// the subtraction |S - R S0 R^T| = 112%), | |dS| - |S0| | = 0.05% |S0|,
// |det dS - det S0| = 0.15% |det S0|, |dp - p0| = 2.6% p0.
TEST(SolidEngine, PrestressRotatesWithTheBody)
{
    const Material m = rubber;
    const SolverSettings s = cubeSettings(m);
    const int n = 16;
    const double mu = elastic(m).mu, K = elastic(m).K;
    const SymMat3T<double> S0 = SymMat3T<double>(0.5, -0.2, -0.3, 0.3, 0.2, 0.1) * (0.02 * mu);
    const double p0 = 0.2 * frobenius(S0);
    const double dt = 0.5 * solidTimeStep(s);
    const int steps = 14;
    const double theta = 0.15;
    const double omega = theta / (steps * dt);
    auto run = [&](bool prestressed) {
        ParticleFields f = centredCube(n, m.rho0);
        f.add<real>(fieldName::deviatoricStress, 6);
        setRigidRotation(f, omega);
        for (std::size_t i = 0; i < f.count(); ++i)
            if (prestressed)
            {
                setTensor(f, fieldName::deviatoricStress, i, S0);
                f.get<real>(fieldName::density)[i] = real(m.rho0 * (1 + p0 / K));  // p = K (rho/rho0 - 1) = p0
            }
        auto engine = runSteps(s, f, dt, steps);
        EXPECT_FALSE(engine->fault());
        return downloadById(*engine);
    };
    const ParticleFields a = run(true), b = run(false);
    auto inCore = [&](std::size_t id) {
        const int i = int(id) / (n * n), j = (int(id) / n) % n, k = int(id) % n;
        auto mid = [&](int c) { return c >= n / 2 - 2 && c < n / 2 + 2; };
        return mid(i) && mid(j) && mid(k);
    };
    const SymMat3T<double> expected = rotatedAboutZ(S0, theta), mirrored = rotatedAboutZ(S0, -theta);
    double err = 0, errUnrotated = 0, errMirrored = 0, errDirect = 0, dNorm = 0, dDet = 0, dp0 = 0;
    for (std::size_t i = 0; i < a.count(); ++i)
    {
        if (!inCore(i)) continue;
        const SymMat3T<double> Sa = tensorAt(a, fieldName::deviatoricStress, i);
        const SymMat3T<double> dS = Sa - tensorAt(b, fieldName::deviatoricStress, i);
        err = std::max(err, frobenius(dS - expected));
        errUnrotated = std::max(errUnrotated, frobenius(dS - S0));
        errMirrored = std::max(errMirrored, frobenius(dS - mirrored));
        errDirect = std::max(errDirect, frobenius(Sa - expected));
        dNorm = std::max(dNorm, std::abs(frobenius(dS) - frobenius(S0)));
        dDet = std::max(dDet, std::abs(determinant(dS) - determinant(S0)));
        dp0 = std::max(dp0, std::abs(double(a.get<real>(fieldName::pressure)[i]) -
                                     double(b.get<real>(fieldName::pressure)[i]) - p0));
    }
    const double s0 = frobenius(S0);
    std::printf("prestress: %d steps, theta %.3f, rim speed %.3g m/s; core: max|dS - R S0 R^T|/|S0| %.3g "
                "(|dS - S0| %.3g, |dS - R^T S0 R| %.3g, without subtraction |S - R S0 R^T| %.3g), "
                "||dS|-|S0||/|S0| %.3g, |det dS - det S0|/|det S0| %.3g, |dp - p0|/p0 %.3g\n",
                steps, theta, omega * dp * (n - 1) / std::sqrt(2.0), err / s0, errUnrotated / s0, errMirrored / s0,
                errDirect / s0, dNorm / s0, dDet / std::abs(determinant(S0)), dp0 / p0);
    EXPECT_LT(err, 0.03 * s0);
    EXPECT_GT(errUnrotated, 0.2 * s0);  // the rotation of S0 is resolved: not S0
    EXPECT_GT(errMirrored, 0.4 * s0);   // and its sense: not R^T S0 R
    EXPECT_LT(dNorm, 0.01 * s0);
    EXPECT_LT(dDet, 0.01 * std::abs(determinant(S0)));
    EXPECT_LT(dp0, 0.05 * p0);
}

// 3. Linear momentum of a free body with a smooth random velocity field.
// The pair terms of eq. (22) use B_i of particle i only (the paper's form),
// so they are antisymmetric only where B_i = B_j (the interior of the
// lattice): near the faces the internal forces do not cancel and the total
// momentum drifts. Observed on this 8^3 cube (more than half of its particles
// on the surface layer), FP32, 100 steps = 2.3 periods of its first
// elastic mode: |P - P0| / sum m|v0| = 2.9e-2 (1e-4 is NOT reached; the same
// with hourglass control, artificial viscosity and artificial pressure off,
// 3.0e-2, so it is the corrected gradient's asymmetry). The bound below
// guards against a regression beyond that.
namespace
{
// |P - P0| / sum m |v0| after 100 steps of a free cube with a random smooth
// velocity field, for the given form of eq. (22)
double freeBodyMomentumDrift(SolidMomentumForm form)
{
    const Material m = rubber;
    SolverSettings s = cubeSettings(m);
    s.solid.momentum = form;
    ParticleFields f = centredCube(8, m.rho0);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    const double L = 8 * dp, amplitude = 0.01 * std::sqrt(elastic(m).mu / m.rho0);
    struct Mode { Vec3T<double> a, k; double phase; };
    std::vector<Mode> modes;
    for (int q = 0; q < 4; ++q)
        modes.push_back({Vec3T<double>(u(rng), u(rng), u(rng)) * amplitude,
                         Vec3T<double>(u(rng), u(rng), u(rng)) * (M_PI / L), M_PI * u(rng)});
    for (std::size_t i = 0; i < f.count(); ++i)
    {
        const Vec3T<double> x = vectorAt(f, fieldName::position, i);
        Vec3T<double> v;
        for (const Mode& md : modes) v += md.a * std::sin(dot(md.k, x) + md.phase);
        setVelocity(f, i, v);
    }
    const Momenta before = momenta(f);
    auto engine = runSteps(s, f, solidTimeStep(s), 100);
    EXPECT_FALSE(engine->fault());
    const Momenta after = momenta(downloadById(*engine));
    const double drift = norm(after.linear - before.linear) / before.momentumScale;
    std::printf("momentum (%s form): |P0|/sum m|v0| %.3g, |P - P0|/sum m|v0| %.3g, |L - L0|/|L0| %.3g\n",
                form == SolidMomentumForm::paper ? "paper" : "conservative", norm(before.linear) / before.momentumScale,
                drift, norm(after.angular - before.angular) / norm(before.angular));
    return drift;
}
}

// The paper's form of eq. (22) (B_i on both stress terms): a drift of
// 2.9e-2 (measured), inherent where B_i != B_j (the cube's surface).
TEST(SolidEngine, FreeBodyConservesLinearMomentumUpToTheGradientCorrection)
{
    EXPECT_LT(freeBodyMomentumDrift(SolidMomentumForm::paper), 5e-2);
}

// The conservative form is pairwise antisymmetric: round-off only (FP32).
TEST(SolidEngine, ConservativeMomentumFormConservesLinearMomentum)
{
    EXPECT_LT(freeBodyMomentumDrift(SolidMomentumForm::conservative), sizeof(real) == 4 ? 1e-4 : 1e-10);
}

// 4. Uniaxial bar under a slowly ramped end traction: 4x4 particles in
// cross-section, clamped at x < 0 (two layers), 20 free layers, the end layer
// loaded with tractionStress (t 0 0), t = 1e-3 E. After a ramp over 5 periods
// of the first axial mode and averaged over 2 more, the mid-bar section must
// obey Hooke's law (sigma_xx = E strain_xx, strain_yy = strain_zz = -nu
// strain_xx), carry the load within the load-introduction error, have
// traction-free sides, and show no odd-even mode along the bar.
// Observed (FP32, default scheme): sigma_xx = 1.27 t, strain_xx = 1.25 t/E,
// sigma_xx / strain_xx = 1.02 E, lateral sigma 0.045 t, layer-pair strains
// [0.80, 1.34] x their mean. Where the excess load comes from:
//   - artificial pressure off (gamma 0): sigma_xx = 1.227 t, lateral sigma
//     0.0006 t, strain_yy/strain_xx = -0.300: the artificial pressure adds
//     ~4.5% t and a lateral stress of 4.4% t (and lowers the apparent nu to 0.28);
//   - the rest comes with the load: 12 of the 16 loaded particles here are on
//     the face's edges or corners; with a 6x6 section sigma_xx = 1.178 t, and
//     sphFsiFoam runs give 1.18 t at 5x5 and 1.08 t at 10x10 (docs/validation.md).
namespace
{
struct BarResult
{
    double t, E, nu;
    double sigmaXX, sigmaLateral, strainXX, strainYY, strainZZ;
    double spacingMin, spacingMax;  // strain of successive layer pairs, time-averaged
};

BarResult barUnderTraction(SolidMomentumForm form = SolidMomentumForm::paper, double gamma = 0.25)
{
    const Material m = rubber;
    const int nClamped = 2, nFree = 20, nx = nClamped + nFree, ny = 4, nz = 4;
    SolverSettings s = solidSettings(dp, m, Vec3T<double>(-0.1, -0.1, -0.1), Vec3T<double>(0.4, 0.1, 0.1));
    s.solid.momentum = form;
    s.solid.gamma = gamma;
    const double t = 1e-3 * m.E;
    const double period = 4 * nFree * dp / std::sqrt(m.E / m.rho0);  // clamped-free bar, first axial mode
    s.tractionRampTime = 5 * period;
    ParticleFields f =
        solidBlock(nx, ny, nz, dp, Vec3T<double>(-(nClamped - 0.5) * dp, -1.5 * dp, -1.5 * dp), m.rho0);
    real* traction = f.add<real>(fieldName::tractionStress, 3);
    const std::size_t n = f.count(), perLayer = std::size_t(ny * nz);
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::size_t layer = i / perLayer;
        std::int32_t& tag = f.get<std::int32_t>(fieldName::tag)[i];
        if (layer < std::size_t(nClamped)) tag |= tagClamped;
        if (layer == std::size_t(nx - 1))
        {
            tag |= tagTraction;
            traction[i] = real(t);
        }
    }
    const double dt = solidTimeStep(s);
    const int rampSteps = int(s.tractionRampTime / dt), averageSteps = int(2 * period / dt);
    auto engine = makeHostEngine(s, f);
    for (int k = 0; k < rampSteps; ++k) engine->step(dt);
    const std::size_t mid = std::size_t(nClamped + nFree / 2);
    BarResult r{t, m.E, m.nu, 0, 0, 0, 0, 0, 1e30, -1e30};
    std::vector<double> layerX(nx, 0.0);
    for (int k = 0; k < averageSteps; ++k)
    {
        engine->step(dt);
        EXPECT_FALSE(engine->fault());
        ParticleFields out;
        engine->download(out);
        const std::int64_t* id = out.get<std::int64_t>(fieldName::id);
        for (std::size_t q = 0; q < out.count(); ++q)
        {
            const std::size_t layer = std::size_t(id[q]) / perLayer;
            layerX[layer] += vectorAt(out, fieldName::position, q).x;
            if (layer != mid) continue;
            const SymMat3T<double> S = tensorAt(out, fieldName::deviatoricStress, q);
            const SymMat3T<double> e = tensorAt(out, fieldName::strain, q);
            const double p = out.get<real>(fieldName::pressure)[q];
            r.sigmaXX += S.xx - p;
            r.sigmaLateral += 0.5 * (S.yy + S.zz) - p;
            r.strainXX += e.xx;
            r.strainYY += e.yy;
            r.strainZZ += e.zz;
        }
    }
    const double samples = double(averageSteps) * double(perLayer);
    for (double* v : {&r.sigmaXX, &r.sigmaLateral, &r.strainXX, &r.strainYY, &r.strainZZ}) *v /= samples;
    for (int i = nClamped + 1; i < nx - 1; ++i)
    {
        const double strain = (layerX[i + 1] - layerX[i]) / (samples * dp) - 1;
        r.spacingMin = std::min(r.spacingMin, strain);
        r.spacingMax = std::max(r.spacingMax, strain);
    }
    const double eps = t / m.E;
    std::printf("bar: %d + %d steps; mid-bar sigma_xx/t %.4f, lateral sigma/t %.4f, strain_xx/(t/E) %.4f, "
                "strain_yy/(-nu t/E) %.4f, strain_zz/(-nu t/E) %.4f; layer-pair strain/(t/E) in [%.3f, %.3f]\n",
                rampSteps, averageSteps, r.sigmaXX / t, r.sigmaLateral / t, r.strainXX / eps,
                r.strainYY / (-m.nu * eps), r.strainZZ / (-m.nu * eps), r.spacingMin / eps, r.spacingMax / eps);
    return r;
}
}

// One run, four physical checks (the run takes ~2 s on one core).
TEST(SolidEngine, BarUnderRampedTractionCarriesUniaxialStress)
{
    const BarResult r = barUnderTraction();
    const double eps = r.t / r.E;
    {
        SCOPED_TRACE("what holds whatever the load: sigma_xx / strain_xx = E, strain_yy / strain_xx = -nu");
        EXPECT_NEAR(r.sigmaXX / r.strainXX, r.E, 0.05 * r.E);
        EXPECT_NEAR(r.strainYY / r.strainXX, -r.nu, 0.1 * r.nu);
        EXPECT_NEAR(r.strainZZ / r.strainXX, -r.nu, 0.1 * r.nu);
    }
    {
        // hourglass control acts between interior particles only (2 x 2 of this
        // 4 x 4 section): a ripple of [0.80, 1.34] x the mean strain remains by
        // the clamp and the loaded end; without the control [-0.05, 2.2]
        SCOPED_TRACE("no odd-even mode: every pair of successive layers carries the mean strain within 40%");
        EXPECT_GT(r.spacingMin, 0.6 * r.strainXX);
        EXPECT_LT(r.spacingMax, 1.4 * r.strainXX);
    }
    {
        // The load level: 2 t dp^2 per particle of the loaded face holds sigma.n = t
        // at a flat face (solidPasses.H, TractionLoad); the particles on the face's
        // edges over-transmit, by an error that falls as the section is resolved:
        // 1.27 t here (4 x 4 across), 1.18 t at 5 x 5 and 1.08 t at 10 x 10 in
        // sphFsiFoam runs (docs/validation.md). Bounded here so that a missing
        // factor 2 (0.6 t) or a doubled load (2.5 t) fails.
        SCOPED_TRACE("the mid-bar stress is the applied traction within the load-introduction error at 4 x 4");
        EXPECT_GT(r.sigmaXX, 1.0 * r.t);
        EXPECT_LT(r.sigmaXX, 1.35 * r.t);
        EXPECT_NEAR(r.sigmaLateral, 0, 0.06 * r.t);  // traction-free sides; the artificial pressure adds 0.044 t
        EXPECT_NEAR(r.strainXX, r.sigmaXX / r.E, 0.05 * eps);
    }
}

// The conservative form conserves momentum, so the clamp takes all of the
// applied load and the mid-bar section carries it exactly: t A from t dp^2
// per loaded particle (a factor 2, as the paper's form needs at the face,
// doubled it: 2.09 t). Without artificial pressure (its always repulsive
// P^a adds about 4 % t): measured sigma_xx = 0.999 t, 1.041 t with the
// default gamma 0.25 (FP32, 2026-12-22).
TEST(SolidEngine, BarWithTheConservativeFormCarriesTheTractionExactly)
{
    const BarResult r = barUnderTraction(SolidMomentumForm::conservative, 0);
    EXPECT_NEAR(r.sigmaXX, r.t, 0.02 * r.t);
    EXPECT_NEAR(r.sigmaXX / r.strainXX, r.E, 0.05 * r.E);
    const BarResult withPressure = barUnderTraction(SolidMomentumForm::conservative);
    EXPECT_GT(withPressure.sigmaXX, 1.0 * withPressure.t);
    EXPECT_LT(withPressure.sigmaXX, 1.08 * withPressure.t);
}

namespace
{
// A 6x3x3 bar in homogeneous extension v_x = r x, soft enough (E = 1 kPa)
// that its stresses barely change that motion over the test (|dv|/v ~ 1e-4).
// An axial spring (along x, rest length dp) then has the strain r t exactly
// (u is integrated from v), a (1,1,0) diagonal one ~ r t / 2, a transverse
// one 0. The failure strain lies a quarter step increment below the axial
// strain after breakStep steps, so exactly the axial springs break, in that
// step, at both ends.
struct ExtensionScene
{
    static constexpr int nx = 6, ny = 3, nz = 3, breakStep = 20;
    static constexpr double rate = 100, failureStrain = 0.01;
    double dt = failureStrain / ((breakStep - 0.25) * rate);
    SolverSettings settings;
    ParticleFields initial;

    explicit ExtensionScene(double epsF = failureStrain)
        : settings(solidSettings(dp, solidMaterial(1e3, 0.3, 1000, epsF), Vec3T<double>(-0.5, -0.5, -0.5),
                                 Vec3T<double>(0.5, 0.5, 0.5))),
          initial(solidBlock(nx, ny, nz, dp, Vec3T<double>(-2.5 * dp, -dp, -dp), 1000))
    {
        for (std::size_t i = 0; i < initial.count(); ++i)
            setVelocity(initial, i, Vec3T<double>(rate * vectorAt(initial, fieldName::position, i).x, 0, 0));
    }

    // lattice neighbours within the spring radius (the 3x3x3 block), and those along x
    static int springs(std::size_t id)
    {
        const int i = int(id) / (ny * nz), j = (int(id) / nz) % ny, k = int(id) % nz;
        auto range = [](int c, int n) { return 1 + (c > 0) + (c < n - 1); };
        return range(i, nx) * range(j, ny) * range(k, nz) - 1;
    }
    static int axialSprings(std::size_t id)
    {
        const int i = int(id) / (ny * nz);
        return (i > 0) + (i < nx - 1);
    }
    // a corner has 7 springs; after its axial one breaks it is a fragment
    // (fracture/breakSprings.H) and loses the other 6 as well
    static bool corner(int i, int j, int k) { return (i % (nx - 1) == 0) && (j % (ny - 1) == 0) && (k % (nz - 1) == 0); }
    // the springs broken once the axial strain reaches the failure strain:
    // the axial ones, every spring of a corner, and the springs to corners
    static int brokenSprings(std::size_t id)
    {
        const int i = int(id) / (ny * nz), j = (int(id) / nz) % ny, k = int(id) % nz;
        if (corner(i, j, k)) return springs(id);
        int toCorners = 0;
        for (int di = -1; di <= 1; ++di)
            for (int dj = -1; dj <= 1; ++dj)
                for (int dk = -1; dk <= 1; ++dk)
                {
                    const int a = i + di, b = j + dj, c = k + dk;
                    const bool axial = dj == 0 && dk == 0;
                    if ((di || dj || dk) && !axial && a >= 0 && a < nx && b >= 0 && b < ny && c >= 0 && c < nz &&
                        corner(a, b, c))
                        ++toCorners;
                }
        return axialSprings(id) + toCorners;
    }
};

int brokenCount(const ParticleFields& f, std::size_t i)
{
    return __builtin_popcount(std::uint32_t(f.get<std::int32_t>(fieldName::brokenSpringMask)[i]));
}
}

// 5a. Brittle failure (section 3.3) in the engine: the axial springs break in
// the first step their strain reaches the failure strain (and the corners,
// left with 6 springs, detach as fragments), the damage is the
// broken fraction of each particle's springs, and a broken spring stays broken
// when the motion is reversed and the spring goes into compression.
TEST(SolidEngineFracture, SpringsBreakAtTheFailureStrainAndStayBroken)
{
    const ExtensionScene scene;
    auto engine = makeHostEngine(scene.settings, scene.initial);
    for (int k = 0; k < ExtensionScene::breakStep - 1; ++k) engine->step(scene.dt);
    const ParticleFields before = downloadById(*engine);
    double maxAxialStrain = 0;
    for (std::size_t i = 0; i < before.count(); ++i)
    {
        EXPECT_EQ(brokenCount(before, i), 0) << "particle " << i << " one step before the failure strain";
        EXPECT_EQ(before.get<real>(fieldName::damage)[i], real(0));
        if (std::size_t(i) + ExtensionScene::ny * ExtensionScene::nz < before.count())
        {
            const std::size_t j = i + ExtensionScene::ny * ExtensionScene::nz;  // axial partner
            const double stretch = vectorAt(before, fieldName::displacement, j).x -
                                   vectorAt(before, fieldName::displacement, i).x;
            maxAxialStrain = std::max(maxAxialStrain, stretch / dp);
        }
    }
    engine->step(scene.dt);
    ParticleFields at = downloadById(*engine);
    std::printf("fracture: axial strain after %d steps %.6g (failure strain %.6g, step increment %.4g)\n",
                ExtensionScene::breakStep - 1, maxAxialStrain, ExtensionScene::failureStrain,
                ExtensionScene::rate * scene.dt);
    EXPECT_LT(maxAxialStrain, ExtensionScene::failureStrain);
    for (std::size_t i = 0; i < at.count(); ++i)
    {
        EXPECT_EQ(brokenCount(at, i), ExtensionScene::brokenSprings(i)) << "particle " << i;
        EXPECT_NEAR(at.get<real>(fieldName::damage)[i],
                    double(ExtensionScene::brokenSprings(i)) / ExtensionScene::springs(i), 1e-6)
            << "particle " << i;
    }
    // reverse the motion: every spring shortens, the axial ones to -failureStrain
    for (std::size_t i = 0; i < at.count(); ++i) setVelocity(at, i, vectorAt(at, fieldName::velocity, i) * -1.0);
    auto reversed = makeHostEngine(scene.settings, at);
    reversed->setTime(ExtensionScene::breakStep * scene.dt);
    for (int k = 0; k < 2 * ExtensionScene::breakStep; ++k) reversed->step(scene.dt);
    ASSERT_FALSE(reversed->fault());
    const ParticleFields after = downloadById(*reversed);
    for (std::size_t i = 0; i < after.count(); ++i)
    {
        EXPECT_EQ(after.get<std::int32_t>(fieldName::brokenSpringMask)[i],
                  at.get<std::int32_t>(fieldName::brokenSpringMask)[i])
            << "particle " << i;
        EXPECT_EQ(after.get<real>(fieldName::damage)[i], at.get<real>(fieldName::damage)[i]);
    }
}

// 5b. Without a failure strain no spring state is kept: no displacement,
// broken-spring mask or damage field, however far the springs are stretched.
TEST(SolidEngineFracture, WithoutFailureStrainNoFractureFieldsExist)
{
    const ExtensionScene scene(0.0);
    auto engine = runSteps(scene.settings, scene.initial, scene.dt, 2 * ExtensionScene::breakStep);
    ASSERT_FALSE(engine->fault());
    ParticleFields out;
    engine->download(out);
    EXPECT_TRUE(out.has(fieldName::deviatoricStress));
    EXPECT_TRUE(out.has(fieldName::strain));
    EXPECT_FALSE(out.has(fieldName::displacement));
    EXPECT_FALSE(out.has(fieldName::brokenSpringMask));
    EXPECT_FALSE(out.has(fieldName::damage));
}

// 6. Restart: 2N steps in one engine equal N steps, download, and N steps of
// a new engine built from the downloaded state, bit for bit in every field.
// The axial springs break before the restart (step 20 < N = 24) and the
// (1,1,0) diagonal ones after it (near step 40 < 2N = 48); the end layer
// carries a ramped traction, so the time of the state matters too. As the
// solver does, the time is set before every step.
TEST(SolidEngineRestart, RestartedRunIsBitIdentical)
{
    ExtensionScene scene;
    scene.settings.tractionRampTime = 30 * scene.dt;
    real* traction = scene.initial.add<real>(fieldName::tractionStress, 3);
    const std::size_t perLayer = ExtensionScene::ny * ExtensionScene::nz;
    for (std::size_t i = scene.initial.count() - perLayer; i < scene.initial.count(); ++i)
    {
        scene.initial.get<std::int32_t>(fieldName::tag)[i] |= tagTraction;
        traction[i] = real(1);  // Pa
    }
    auto advance = [&](ParticleEngine& engine, int from, int to) {
        for (int k = from; k < to; ++k)
        {
            engine.setTime(k * scene.dt);
            engine.step(scene.dt);
        }
    };
    const int N = ExtensionScene::breakStep + 4;
    auto whole = makeHostEngine(scene.settings, scene.initial);
    advance(*whole, 0, 2 * N);
    auto first = makeHostEngine(scene.settings, scene.initial);
    advance(*first, 0, N);
    ParticleFields half;
    first->download(half);
    auto second = makeHostEngine(scene.settings, half);
    advance(*second, N, 2 * N);
    ParticleFields a, b;
    whole->download(a);
    second->download(b);
    ASSERT_EQ(a.count(), b.count());
    for (const FieldArray& fa : a.fields())
    {
        const FieldArray* fb = b.find(fa.name);
        ASSERT_NE(fb, nullptr) << fa.name;
        EXPECT_TRUE(fa.bytes == fb->bytes) << "field " << fa.name << " differs after the restart";
    }
    EXPECT_TRUE(a.identical(b));
    // springs broke on both sides of the restart
    const ParticleFields h = sortedById(half), e = sortedById(a);
    int brokenAtRestart = 0, brokenAtEnd = 0;
    for (std::size_t i = 0; i < e.count(); ++i)
    {
        brokenAtRestart += brokenCount(h, i);
        brokenAtEnd += brokenCount(e, i);
    }
    std::printf("restart: broken spring ends at step %d: %d, at step %d: %d\n", N, brokenAtRestart, 2 * N,
                brokenAtEnd);
    EXPECT_GT(brokenAtRestart, 0);
    EXPECT_GT(brokenAtEnd, brokenAtRestart);
}

// 7. A solid-only case runs the solid's passes and none of the fluid's.
TEST(SolidEngineStages, SolidOnlyCaseRunsNoFluidStage)
{
    const SolverSettings s = cubeSettings(rubber);
    auto engine = makeHostEngine(s, centredCube(4, rubber.rho0));
    engine->enableTimings(true);
    for (int k = 0; k < 3; ++k) engine->step(solidTimeStep(s));
    const std::vector<std::string>& names = engine->timings().names;
    auto has = [&](const char* stage) { return std::find(names.begin(), names.end(), stage) != names.end(); };
    EXPECT_TRUE(has("solidRates"));
    for (const char* fluid : {"fluidRates", "wallExtrapolation", "velocityGradient", "equationOfState", "selectParticles"})
        EXPECT_FALSE(has(fluid)) << fluid;
}
