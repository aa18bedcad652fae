// Initial velocity of solid blocks: the cantilever's first bending mode (its
// end values and that it is a free-clamped mode of the beam equation), uniform
// blocks, clamped particles at rest, the case summary, and the reading of the
// initialVelocity sub-dictionary with its errors.
#include "particleGeneration/caseSummary.H"
#include "particleGeneration/generateParticles.H"
#include "particleGeneration/readInitialVelocity.H"
#include <gtest/gtest.h>
#include <cmath>

using namespace sph;

namespace
{
const double L = 0.2, tip = 0.570266;

// d^n phi/ds^n at s by central differences of step e
double derivative(const CantileverModeShape& phi, int n, double s, double e)
{
    if (n == 0) return phi(s);
    return (derivative(phi, n - 1, s + e / 2, e) - derivative(phi, n - 1, s - e / 2, e)) / e;
}

BlockParticlesSpec plateSpec(const InitialVelocity& v)
{
    BlockParticlesSpec s;
    s.dp = 0.01;
    s.domain = Box{Point(-1, -1, -1), Point(1, 1, 1)};
    s.materials.push_back(MaterialSpec{"rubber", MaterialType::solid, 1000, 0, 0, 2e6, 0.3975, {}});
    SolidBlockSpec plate;
    plate.name = "plate";
    plate.box = Box{Point(-0.04, 0, 0), Point(L, 0.02, 0.02)};  // 24 x 2 x 2 particles
    plate.material = "rubber";
    plate.clamped.push_back(ZoneSpec{"root", Box{Point(-0.04, 0, 0), Point(0, 0.02, 0.02)}, {}});
    plate.initialVelocity = v;
    s.solids.push_back(plate);
    return s;
}

CantileverBendingMode plateMode()
{
    CantileverBendingMode m;
    m.clampedEnd = 0;
    m.axis = 0;
    m.direction = 2;
    m.length = L;
    m.tipVelocity = tip;
    return m;
}

std::string errorText(const std::string& dictText)
{
    try { readInitialVelocity(Dictionary::parseString(dictText, "blockParticlesDict")); }
    catch (const FatalError& e) { return e.what(); }
    return "";
}
}

TEST(CantileverModeShape, zeroAtTheRootAndOneAtTheTip)
{
    const CantileverModeShape phi{L, CantileverModeShape::firstModeKL};
    EXPECT_EQ(phi(0), 0);
    EXPECT_NEAR(phi(L), 1, 1e-12);
    // a clamped root: phi'(0) = 0; phi ~ s^2 there, so the slope over 1e-5 L is O(1e-5)
    const double e = 1e-5 * L;
    EXPECT_LT(std::fabs((phi(e) - phi(0)) / e), 1e-4 / L);
    // the slope of the mode at the tip is O(1/L): the check above can fail
    EXPECT_GT((phi(L) - phi(L - e)) / e, 1 / L);
    // monotonic from root to tip
    for (int k = 1; k <= 20; ++k) EXPECT_GT(phi(k * L / 20), phi((k - 1) * L / 20));
}

TEST(CantileverModeShape, isTheFirstFreeClampedModeOfTheBeamEquation)
{
    const double kL = CantileverModeShape::firstModeKL, k = kL / L;
    const CantileverModeShape phi{L, kL};
    // phi'''' = k^4 phi inside the beam (a step of L/200 keeps the round-off of
    // the fourth difference small; its truncation error, ~(k e)^2/6 times the
    // cancellation of the hyperbolic terms, stays below 1e-4)
    const double e4 = 5e-3 * L;
    for (double s : {0.25 * L, 0.5 * L, 0.75 * L})
        EXPECT_NEAR(derivative(phi, 4, s, e4) / (std::pow(k, 4) * phi(s)), 1, 2e-4) << "s = " << s;
    // free end: no moment (phi'' = 0, true of this form for any kL) and no
    // shear force (phi''' = 0, only where cos kL cosh kL = -1), relative to
    // their values at the clamped root
    const double e = 1e-3 * L;
    const double m0 = derivative(phi, 2, 2 * e, e), v0 = derivative(phi, 3, 2 * e, e);
    EXPECT_LT(std::fabs(derivative(phi, 2, L, e) / m0), 1e-5);
    EXPECT_LT(std::fabs(derivative(phi, 3, L, e) / v0), 1e-4);
    // another kL is not a mode: the free end carries a shear force
    const CantileverModeShape wrong{L, 2.0};
    EXPECT_GT(std::fabs(derivative(wrong, 3, L, e) / derivative(wrong, 3, 2 * e, e)), 1e-2);
}

TEST(InitialVelocity, cantileverBlockFollowsTheModeShapeAndClampedParticlesRest)
{
    const GeneratedCase g = generateParticles(plateSpec(cantileverBendingVelocity(plateMode())));
    const std::size_t n = g.particles.count();
    ASSERT_EQ(n, 24u * 2u * 2u);
    const real* x = g.particles.get<real>(fieldName::position);
    const real* v = g.particles.get<real>(fieldName::velocity);
    const auto* tag = g.particles.get<std::int32_t>(fieldName::tag);
    const CantileverModeShape phi{L, CantileverModeShape::firstModeKL};
    std::size_t moving = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const double px = x[i];
        EXPECT_EQ(v[i], 0);
        EXPECT_EQ(v[n + i], 0);
        if (px < 0) { EXPECT_TRUE(tag[i] & tagClamped); }
        if (tag[i] & tagClamped) { EXPECT_EQ(v[2 * n + i], 0) << "x = " << px; continue; }
        EXPECT_NEAR(v[2 * n + i], tip * phi(px), 1e-6 * tip) << "x = " << px;
        ++moving;
    }
    EXPECT_EQ(moving, 20u * 4u);
    EXPECT_EQ(g.bodies[0].clamped, 4u * 4u);
    // the outermost particles stand dp/2 inside the tip
    EXPECT_NEAR(g.bodies[0].maxInitialSpeed, tip * phi(L - 0.005), 1e-12);
    EXPECT_NE(g.bodies[0].initialVelocity.find("cantileverBendingMode: v_z = 0.570266 m/s"), std::string::npos)
        << g.bodies[0].initialVelocity;
}

TEST(InitialVelocity, particlesBehindTheRootOfAnUnclampedBlockRest)
{
    BlockParticlesSpec s = plateSpec(cantileverBendingVelocity(plateMode()));
    s.solids[0].clamped.clear();
    const GeneratedCase g = generateParticles(s);
    const std::size_t n = g.particles.count();
    const real* x = g.particles.get<real>(fieldName::position);
    const real* v = g.particles.get<real>(fieldName::velocity);
    for (std::size_t i = 0; i < n; ++i)
        if (x[i] < 0) { EXPECT_EQ(v[2 * n + i], 0) << "x = " << x[i]; }
}

TEST(InitialVelocity, uniformBlockMovesAsOneExceptItsClampedParticles)
{
    const GeneratedCase g = generateParticles(plateSpec(uniformVelocity(Point(0, 0, 0.1))));
    const std::size_t n = g.particles.count();
    const real* v = g.particles.get<real>(fieldName::velocity);
    const auto* tag = g.particles.get<std::int32_t>(fieldName::tag);
    for (std::size_t i = 0; i < n; ++i)
        EXPECT_EQ(v[2 * n + i], (tag[i] & tagClamped) ? real(0) : real(0.1));
    EXPECT_NEAR(g.bodies[0].maxInitialSpeed, 0.1, 1e-15);
    EXPECT_EQ(g.bodies[0].initialVelocity, "uniform (0 0 0.1) m/s");
}

TEST(InitialVelocity, blockWithoutOneStartsAtRest)
{
    const GeneratedCase g = generateParticles(plateSpec(InitialVelocity{}));
    const real* v = g.particles.get<real>(fieldName::velocity);
    for (std::size_t i = 0; i < 3 * g.particles.count(); ++i) EXPECT_EQ(v[i], 0);
    EXPECT_EQ(g.bodies[0].initialVelocity, "");
    EXPECT_EQ(g.bodies[0].maxInitialSpeed, 0);
}

TEST(InitialVelocity, summaryReportsItAndTheTimeStepCountsItsSpeed)
{
    const BlockParticlesSpec s = plateSpec(uniformVelocity(Point(0, 0, 5)));
    const GeneratedCase g = generateParticles(s);
    const std::string t = particleTables(g);
    EXPECT_NE(t.find("initial velocity uniform (0 0 5) m/s; max |v| 5 m/s (clamped particles at rest)"),
              std::string::npos) << t;
    const StableTimeStep dt = stableTimeStep(s, g);
    EXPECT_EQ(dt.maxSpeed, 5);
    EXPECT_DOUBLE_EQ(dt.acoustic, 0.25 * g.h / (dt.cMax + 5));
}

TEST(ReadInitialVelocity, readsBothModels)
{
    const InitialVelocity u = readInitialVelocity(Dictionary::parseString("type uniform; value (1 2 3);"));
    EXPECT_EQ(u.type, "uniform");
    const Point pu = u.at(Point(7, 8, 9));
    EXPECT_EQ(pu.x, 1);
    EXPECT_EQ(pu.y, 2);
    EXPECT_EQ(pu.z, 3);

    // along y from a root at y = 0.1, velocity along x, a given kL
    const InitialVelocity c = readInitialVelocity(Dictionary::parseString(
        "type cantileverBendingMode; clampedEnd 0.1; axis y; direction x; length 0.5; tipVelocity -2; kL 1.9;"));
    EXPECT_EQ(c.type, "cantileverBendingMode");
    const CantileverModeShape phi{0.5, 1.9};
    const Point p = c.at(Point(3, 0.35, 4));
    EXPECT_NEAR(p.x, -2 * phi(0.25), 1e-15);
    EXPECT_EQ(p.y, 0);
    EXPECT_EQ(p.z, 0);
    EXPECT_EQ(c.at(Point(3, 0.05, 4)).x, 0);  // behind the root
    EXPECT_NEAR(c.at(Point(0, 0.6, 0)).x, -2, 1e-12);
}

TEST(ReadInitialVelocity, errorsNameTheKeywordAndLine)
{
    const std::string type = errorText("\ntype bendingMode;");
    EXPECT_NE(type.find("blockParticlesDict:2"), std::string::npos) << type;
    EXPECT_NE(type.find("valid choices: cantileverBendingMode uniform"), std::string::npos) << type;

    const std::string same = errorText("type cantileverBendingMode; clampedEnd 0; axis x;\ndirection x; length 1; tipVelocity 1;");
    EXPECT_NE(same.find("blockParticlesDict:2"), std::string::npos) << same;
    EXPECT_NE(same.find("must differ from 'axis'"), std::string::npos) << same;

    const std::string misspelled = errorText("type cantileverBendingMode; clampedEnd 0; axis x; direction z;\n"
                                             "length 1; tipVelcity 1;");
    EXPECT_NE(misspelled.find("did you mean 'tipVelocity'"), std::string::npos) << misspelled;

    const std::string length = errorText("type cantileverBendingMode; clampedEnd 0; axis x; direction z;\n"
                                         "length 0; tipVelocity 1;");
    EXPECT_NE(length.find("'length'"), std::string::npos) << length;
    EXPECT_NE(length.find("blockParticlesDict:2"), std::string::npos) << length;

    const std::string axis = errorText("type cantileverBendingMode; clampedEnd 0; axis r; direction z; length 1; tipVelocity 1;");
    EXPECT_NE(axis.find("valid choices: x y z"), std::string::npos) << axis;

    const std::string value = errorText("type uniform;");
    EXPECT_NE(value.find("'value'"), std::string::npos) << value;
}
