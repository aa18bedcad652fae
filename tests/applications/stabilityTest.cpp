// The solver never writes a non-finite or runaway state and never lets a
// particle that left the domain reach the neighbour grid:
//   - the health check after every step names the first bad particle (lowest
//     id), the field, the step, and stops with exit 1 before writing the step;
//     the last written time is the last good state and a run restarts from it
//   - particles outside the domain box are removed at the start of a step,
//     counted by kind and reported, and the run goes on (also when none is left)
//   - a single particle and a scene without fluid run
//   - the stream compaction of the device fields keeps the order and every field
#include "../unit/sphCore/coreParticleFields.H"
#include "appTestSupport.H"
#include "../unit/sphCore/compactionCheck.H"
#include "caseIO/stateFile.H"
#include "caseIO/timeDirectories.H"
#include "solver/particleEngine.H"
#include "sphCore/deviceFields.H"
#include "sphCore/hostExec.H"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <regex>

using namespace sph;
using namespace sph::test;

namespace
{
// ---- engine level: the health rule on hand-made states ----------------------

// n fluid particles on a line inside the box [0, 1]^3 (ids n-1 .. 0, so index
// and id orders differ), at rest, rho = rho0 = 1000
ParticleFields lineOfParticles(std::size_t n)
{
    ParticleFields f = coreParticleFields(n);
    real* p = f.get<real>(fieldName::position);
    real* rho = f.get<real>(fieldName::density);
    real* m = f.get<real>(fieldName::mass);
    std::int32_t* body = f.get<std::int32_t>(fieldName::body);
    std::int64_t* id = f.get<std::int64_t>(fieldName::id);
    for (std::size_t i = 0; i < n; ++i)
    {
        p[i] = real(0.05 + 0.9 * double(i) / double(n));
        p[n + i] = real(0.5);
        p[2 * n + i] = real(0.5);
        rho[i] = 1000;
        m[i] = 1;
        body[i] = 3;
        id[i] = std::int64_t(n - 1 - i);
    }
    return f;
}

// free fall in the box [0, 1]^3, water of c0 = 10 m/s (speed limit 1000 m/s)
SolverSettings freeFallSettings(double gz)
{
    SolverSettings s;
    s.dp = 0.05;
    s.gravity = Vec3T<double>(0, 0, gz);
    s.domainMin = Vec3T<double>(0, 0, 0);
    s.domainMax = Vec3T<double>(1, 1, 1);
    s.fluidModel = FluidModel::freeFall;
    Material water;
    water.name = "water";
    water.isFluid = true;
    water.rho0 = 1000;
    water.c0 = 10;
    s.materials.push_back(water);
    s.fluidMaterial = 0;
    return s;
}

std::size_t indexOfId(const ParticleFields& f, std::int64_t id)
{
    const std::int64_t* ids = f.get<std::int64_t>(fieldName::id);
    for (std::size_t i = 0; i < f.count(); ++i)
        if (ids[i] == id) return i;
    ADD_FAILURE() << "no particle id " << id;
    return 0;
}

TEST(HealthCheck, aHealthyStateHasNoFaultAndGivesTheMaxSpeed)
{
    ParticleFields f = lineOfParticles(10);
    f.get<real>(fieldName::velocity)[4] = real(3);  // vx of one particle
    const auto engine = makeHostEngine(freeFallSettings(0), f);
    EXPECT_FALSE(engine->fault().has_value());
    EXPECT_EQ(engine->maxSpeed(), 3.0);
    engine->step(1e-3);
    EXPECT_FALSE(engine->fault().has_value());
    EXPECT_EQ(engine->maxSpeed(), 3.0);
    EXPECT_EQ(engine->takeRemoved().total(), 0u);
}

TEST(HealthCheck, aRunawaySpeedAfterAStepNamesTheLowestIdAndItsState)
{
    // vz = -999.95 m/s is below the limit 1000 m/s; one step of g = -10 m/s^2,
    // dt = 0.01 s takes it to -1000.05 m/s
    ParticleFields f = lineOfParticles(10);
    real* v = f.get<real>(fieldName::velocity);
    for (std::int64_t id : {6, 2, 8}) v[2 * 10 + indexOfId(f, id)] = real(-999.95);
    const auto engine = makeHostEngine(freeFallSettings(-10), f);
    ASSERT_FALSE(engine->fault().has_value());
    engine->step(0.01);
    const auto fault = engine->fault();
    ASSERT_TRUE(fault.has_value());
    EXPECT_EQ(fault->field, FaultField::speed);
    EXPECT_STREQ(faultFieldName(fault->field), "speed");
    EXPECT_EQ(fault->id, 2);
    EXPECT_EQ(fault->kind, ParticleKind::fluid);
    EXPECT_EQ(fault->body, 3);
    EXPECT_EQ(fault->speedLimit, 1000.0);
    EXPECT_NEAR(fault->velocity.z, -1000.05, 1e-3);
    const std::size_t i = indexOfId(f, 2);
    const real* p = f.get<real>(fieldName::position);
    EXPECT_EQ(fault->position.x, double(p[i]));
    EXPECT_NEAR(fault->position.z, 0.5 - 0.01 * 1000.0, 1e-3);  // z + dt (v0 + v1) / 2
}

TEST(HealthCheck, eachFieldIsCheckedInItsOrder)
{
    const real nan = std::numeric_limits<real>::quiet_NaN(), inf = std::numeric_limits<real>::infinity();
    struct Case
    {
        const char* field;
        int component;
        real value;
        FaultField expected;
    };
    const Case cases[] = {{fieldName::position, 1, nan, FaultField::position},
                          {fieldName::velocity, 2, inf, FaultField::velocity},
                          {fieldName::velocity, 0, real(1001), FaultField::speed},
                          {fieldName::density, 0, nan, FaultField::density},
                          {fieldName::density, 0, real(500), FaultField::densityRange},   // 0.5 rho0: outside
                          {fieldName::density, 0, real(2000), FaultField::densityRange},  // 2 rho0: outside
                          {fieldName::pressure, 0, -inf, FaultField::pressure}};
    for (const Case& c : cases)
    {
        SCOPED_TRACE(std::string(c.field) + " " + std::to_string(double(c.value)));
        ParticleFields f = lineOfParticles(10);
        const std::size_t i = indexOfId(f, 5);
        f.get<real>(c.field)[std::size_t(c.component) * 10 + i] = c.value;
        // a later test of the same particle also fails: the first one is named
        f.get<real>(fieldName::pressure)[i] = nan;
        const auto engine = makeHostEngine(freeFallSettings(0), f);
        const auto fault = engine->fault();
        ASSERT_TRUE(fault.has_value());
        EXPECT_EQ(fault->field, c.expected);
        EXPECT_EQ(fault->id, 5);
        EXPECT_EQ(fault->densityLow, 500.0);
        EXPECT_EQ(fault->densityHigh, 2000.0);
    }
}

TEST(HealthCheck, densityBoundsApplyToFluidOnlyAndAreOpen)
{
    ParticleFields f = lineOfParticles(10);
    real* rho = f.get<real>(fieldName::density);
    rho[indexOfId(f, 1)] = real(500.1);
    rho[indexOfId(f, 2)] = real(1999.9);
    const std::size_t wall = indexOfId(f, 3);
    f.get<std::int8_t>(fieldName::kind)[wall] = std::int8_t(ParticleKind::wall);
    rho[wall] = real(100);
    EXPECT_FALSE(makeHostEngine(freeFallSettings(0), f)->fault().has_value());
}

TEST(HealthCheck, withoutIdTheIndexNamesTheParticle)
{
    ParticleFields f = lineOfParticles(10);
    f.remove(fieldName::id);
    f.remove(fieldName::body);
    f.get<real>(fieldName::density)[7] = std::numeric_limits<real>::quiet_NaN();
    const auto fault = makeHostEngine(freeFallSettings(0), f)->fault();
    ASSERT_TRUE(fault.has_value());
    EXPECT_EQ(fault->id, 7);
    EXPECT_EQ(fault->body, -1);
    EXPECT_EQ(fault->field, FaultField::density);
}

TEST(DomainRemoval, particlesOutsideTheBoxAreRemovedAtTheStartOfAStepAndCountedByKind)
{
    ParticleFields f = lineOfParticles(10);
    real* p = f.get<real>(fieldName::position);
    std::int8_t* kind = f.get<std::int8_t>(fieldName::kind);
    p[indexOfId(f, 0)] = real(-0.01);                 // x below the box
    p[2 * 10 + indexOfId(f, 4)] = real(1.0 + 1e-3);   // z above the box (beyond the 1e-3 dp margin)
    p[10 + indexOfId(f, 7)] = real(1.5);              // y above the box, a wall
    kind[indexOfId(f, 7)] = std::int8_t(ParticleKind::wall);
    p[indexOfId(f, 9)] = real(1.0 + 1e-5);            // within the margin: kept
    const auto engine = makeHostEngine(freeFallSettings(0), f);
    EXPECT_FALSE(engine->fault().has_value());
    engine->step(1e-3);
    EXPECT_EQ(engine->particleCount(), 7u);
    const RemovedParticles r = engine->takeRemoved();
    EXPECT_EQ(r.byKind[int(ParticleKind::fluid)], 2u);
    EXPECT_EQ(r.byKind[int(ParticleKind::wall)], 1u);
    EXPECT_EQ(r.byKind[int(ParticleKind::solid)], 0u);
    EXPECT_EQ(engine->takeRemoved().total(), 0u);  // taken
    ParticleFields out;
    engine->download(out);
    ASSERT_EQ(out.count(), 7u);
    std::vector<std::int64_t> ids(out.get<std::int64_t>(fieldName::id), out.get<std::int64_t>(fieldName::id) + 7);
    std::sort(ids.begin(), ids.end());
    EXPECT_EQ(ids, (std::vector<std::int64_t>{1, 2, 3, 5, 6, 8, 9}));
    engine->step(1e-3);
    EXPECT_EQ(engine->particleCount(), 7u);
    EXPECT_EQ(engine->takeRemoved().total(), 0u);
}

TEST(DomainRemoval, allParticlesMayLeave)
{
    ParticleFields f = lineOfParticles(4);
    for (std::size_t i = 0; i < 4; ++i) f.get<real>(fieldName::position)[2 * 4 + i] = real(-1);
    const auto engine = makeHostEngine(freeFallSettings(-10), f);
    engine->step(1e-3);
    EXPECT_EQ(engine->particleCount(), 0u);
    EXPECT_EQ(engine->takeRemoved().byKind[int(ParticleKind::fluid)], 4u);
    engine->step(1e-3);
    EXPECT_FALSE(engine->fault().has_value());
    EXPECT_EQ(engine->maxSpeed(), 0.0);
    ParticleFields out;
    engine->download(out);
    EXPECT_EQ(out.count(), 0u);
    EXPECT_TRUE(out.has(fieldName::position));
}

// ---- the compaction of DeviceFields (CPU backend) ---------------------------



TEST(Compaction, randomKeepFlagsKeepOrderAndEveryField)
{
    std::mt19937 rng(20260214);
    for (std::size_t n : {1u, 7u, 1000u, 20000u})
        for (double p : {0.0, 0.1, 0.5, 0.97, 1.0})
        {
            SCOPED_TRACE("n = " + std::to_string(n) + ", keep probability " + std::to_string(p));
            const ParticleFields host = test::randomFields(n, rng);
            std::bernoulli_distribution b(p);
            std::vector<std::uint32_t> keep(n);
            for (auto& k : keep) k = b(rng) ? 1u : 0u;
            test::expectCompaction<HostExec>(host, keep);
        }
}

TEST(Compaction, emptyFieldsStayEmpty)
{
    DeviceFields<HostExec> dev;
    std::mt19937 rng(1);
    dev.upload(test::randomFields(0, rng));
    EXPECT_EQ(dev.compact(nullptr), 0u);
    EXPECT_EQ(dev.count(), 0u);
}

// ---- end to end: sphFsiFoam on small cases -----------------------------------

bool allFinite(const ParticleFields& s)
{
    for (const FieldArray& f : s.fields())
    {
        const std::size_t n = f.count() * std::size_t(f.components);
        if (f.type == FieldType::float32)
            for (std::size_t i = 0; i < n; ++i)
                if (!std::isfinite(f.data<float>()[i])) return false;
        if (f.type == FieldType::float64)
            for (std::size_t i = 0; i < n; ++i)
                if (!std::isfinite(f.data<double>()[i])) return false;
    }
    return true;
}

void expectEveryWrittenStateFinite(const CaseCopy& c)
{
    for (const std::string& t : c.times())
        EXPECT_TRUE(allFinite(readState(stateFilePath(c.str(), t)))) << "time " << t << " holds a non-finite value";
}

TEST(Unstable, aTooSmallSoundSpeedStopsWithTheParticleFieldAndStepBeforeWritingIt)
{
    // c0 = 2 m/s for a 0.1 m water column: far too compressible, the state
    // blows up within a few dozen steps of 1 ms; every 5th step is written
    CaseCopy c(testCase("damBreakTiny"), "damBreakTiny");
    c.replace("constant/physicalProperties", "c0 10;", "c0 2;");
    c.set("system/controlDict", "deltaT", "1e-3");
    c.set("system/controlDict", "endTime", "0.5");
    c.set("system/controlDict", "writeControl", "timeStep");
    c.set("system/controlDict", "writeInterval", "5");
    ASSERT_EQ(c.blockParticles().exitCode, 0);
    const AppResult r = c.sphFsiFoam({"-device", "cpu"});
    ASSERT_EQ(r.exitCode, 1) << r.out << r.err;
    EXPECT_NE(r.err.find("FATAL ERROR: Unstable solution"), std::string::npos) << r.err;
    std::smatch m;
    const std::regex diagnostic("particle id ([0-9]+) \\((fluid|wall|solid), body ([0-9]+)\\) has [^\\[]*\\[field "
                                "(position|velocity|speed|density|pressure)\\] at position \\([^)]*\\) after "
                                "step ([0-9]+) \\(t = ([0-9.e-]+)\\)");
    ASSERT_TRUE(std::regex_search(r.err, m, diagnostic)) << r.err;
    const long failedStep = std::stol(m[5]);
    ASSERT_GT(failedStep, 5) << "the blow-up should come after a few written steps:\n" << r.err;
    EXPECT_EQ(r.out.find("\nEnd\n"), std::string::npos);

    // the failed step was not written; the last good state is the last written one
    const std::vector<std::string> times = c.times();
    ASSERT_GE(times.size(), 2u);
    StateMetadata last;
    const ParticleFields good = readState(stateFilePath(c.str(), times.back()), &last);
    EXPECT_EQ(last.timeIndex, (failedStep - 1) / 5 * 5);
    EXPECT_EQ(good.count(), 560u);
    EXPECT_NE(r.err.find("the last good state is time " + times.back() + " (step " +
                         std::to_string(last.timeIndex) + ", " + stateFilePath(c.str(), times.back()) + ")"),
              std::string::npos)
        << r.err;
    expectEveryWrittenStateFinite(c);
    EXPECT_EQ(c.tempFiles(), std::vector<std::string>{});

    // with a sound speed that suits the case, the run goes on from that state
    c.replace("constant/physicalProperties", "c0 2;", "c0 10;");
    c.set("system/controlDict", "deltaT", "2e-4");
    c.set("system/controlDict", "endTime", std::to_string(last.time + 0.001));
    c.set("system/controlDict", "writeControl", "runTime");
    c.set("system/controlDict", "writeInterval", "1");
    const AppResult restart = c.sphFsiFoam({"-device", "cpu"});
    ASSERT_EQ(restart.exitCode, 0) << restart.out << restart.err;
    EXPECT_NE(restart.out.find("Reading time " + times.back() + ": 560 particles"), std::string::npos) << restart.out;
    expectEveryWrittenStateFinite(c);
}

TEST(Unstable, aNonFiniteInitialStateIsRefusedNamingTheParticle)
{
    CaseCopy c(testCase("freeFall"), "freeFall");
    ASSERT_EQ(c.blockParticles().exitCode, 0);
    StateMetadata meta;
    ParticleFields s = readState(stateFilePath(c.str(), "0"), &meta);
    const std::size_t i = indexOfId(s, 17);
    s.get<real>(fieldName::velocity)[s.count() + i] = std::numeric_limits<real>::quiet_NaN();
    writeState(stateFilePath(c.str(), "0"), s, meta);
    const AppResult r = c.sphFsiFoam();
    EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
    EXPECT_NE(r.err.find("FATAL ERROR: Unhealthy initial state"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("particle id 17 (fluid, body 0) has a non-finite velocity (0 nan 0) [field velocity]"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(c.times(), std::vector<std::string>{"0"});
}

// free fall out of the bottom of a domain that ends at z = -0.2 (particles
// start at z >= 0 and fall 5 t^2)
class LeavingDomain : public ::testing::Test
{
protected:
    CaseCopy c{testCase("freeFall"), "freeFall"};
    void SetUp() override
    {
        c.replace("system/blockParticlesDict", "min (-1 -1 -2);", "min (-1 -1 -0.2);");
        c.set("system/controlDict", "writeInterval", "0.1");
        ASSERT_EQ(c.blockParticles().exitCode, 0);
    }
    // particles still inside after the step before the last one (those that
    // leave in the last step are removed at the start of the next)
    std::size_t expectedFinalCount(double endTime, double dt) const
    {
        const ParticleFields s = readState(stateFilePath(c.str(), "0"));
        const double t = endTime - dt;
        std::size_t n = 0;
        for (std::size_t i = 0; i < s.count(); ++i)
            n += double(s.get<real>(fieldName::position)[2 * s.count() + i]) - 5 * t * t >= -0.2;
        return n;
    }
    // the numbers of the "removed N particles ... (total M; fluid K)" lines
    static std::vector<std::size_t> totals(const std::string& log)
    {
        std::vector<std::size_t> t;
        const std::regex line("    removed ([0-9]+) particles that left the domain \\(total ([0-9]+); fluid ([0-9]+)\\)\n");
        for (auto it = std::sregex_iterator(log.begin(), log.end(), line); it != std::sregex_iterator(); ++it)
        {
            EXPECT_EQ((*it)[1], (*it)[3]) << "only fluid leaves";
            t.push_back(std::stoul((*it)[2]));
        }
        return t;
    }
};

TEST_F(LeavingDomain, particlesBelowTheBottomAreRemovedCountedAndTheRunGoesOn)
{
    c.set("system/controlDict", "endTime", "0.28");
    const AppResult r = c.sphFsiFoam();
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    const std::size_t expected = expectedFinalCount(0.28, 0.001);
    EXPECT_EQ(expected, 75u);  // two of five layers of 25 left
    const ParticleFields last = readState(stateFilePath(c.str(), "0.28"));
    EXPECT_EQ(last.count(), expected);
    const std::vector<std::size_t> t = totals(r.out);
    ASSERT_FALSE(t.empty()) << r.out;
    EXPECT_EQ(t.back(), 125u - expected) << r.out;
    EXPECT_TRUE(std::is_sorted(t.begin(), t.end()));
    EXPECT_NE(r.out.find("    writing time 0.28 (75 particles)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\nEnd\n"), std::string::npos);
    expectEveryWrittenStateFinite(c);
}

TEST_F(LeavingDomain, theRunGoesOnWhenNoParticleIsLeft)
{
    c.set("system/controlDict", "endTime", "0.5");
    const AppResult r = c.sphFsiFoam();
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_EQ(readState(stateFilePath(c.str(), "0.5")).count(), 0u);
    const std::vector<std::size_t> t = totals(r.out);
    ASSERT_FALSE(t.empty()) << r.out;
    EXPECT_EQ(t.back(), 125u);
    EXPECT_NE(r.out.find("\nEnd\n"), std::string::npos);
}

TEST_F(LeavingDomain, restartIsBitIdenticalWhileParticlesLeave)
{
    // one run to 0.32 against one stopped at 0.24 (one layer has left) and
    // restarted: the same bytes at 0.32 (three layers have left)
    c.set("system/controlDict", "endTime", "0.32");
    c.set("system/controlDict", "writeInterval", "0.08");
    CaseCopy b{c.dir(), "freeFallB"};
    ASSERT_EQ(c.sphFsiFoam().exitCode, 0);
    b.set("system/controlDict", "endTime", "0.24");
    ASSERT_EQ(b.sphFsiFoam().exitCode, 0);
    b.set("system/controlDict", "endTime", "0.32");
    const AppResult second = b.sphFsiFoam();
    ASSERT_EQ(second.exitCode, 0) << second.out << second.err;
    ASSERT_EQ(b.times(), c.times());
    EXPECT_EQ(readState(stateFilePath(c.str(), "0.24")).count(), 100u);
    EXPECT_EQ(readState(stateFilePath(c.str(), "0.32")).count(), 50u);
    EXPECT_TRUE(readRawState(stateFilePath(c.str(), "0.32")) == readRawState(stateFilePath(b.str(), "0.32")));
}

// ---- tiny scenes --------------------------------------------------------------

void writeScene(const CaseCopy& c, const std::string& fluidAndWalls)
{
    writeText(c / "system/blockParticlesDict",
              "FoamFile { format ascii; class dictionary; object blockParticlesDict; }\n"
              "dp 0.025;\n"
              "domain { min (-0.1 -0.1 -0.1); max (0.2 0.2 0.25); }\n" +
                  fluidAndWalls);
}

TEST(TinyScene, aSingleFluidParticleRuns)
{
    CaseCopy c(testCase("damBreakTiny"), "damBreakTiny");
    writeScene(c, "fluid { drop { min (0 0 0); max (0.025 0.025 0.025); material water; } }\n");
    ASSERT_EQ(c.blockParticles().exitCode, 0);
    ASSERT_EQ(readState(stateFilePath(c.str(), "0")).count(), 1u);
    const AppResult r = c.sphFsiFoam({"-device", "cpu"});
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    const ParticleFields last = readState(stateFilePath(c.str(), "0.004"));
    ASSERT_EQ(last.count(), 1u);
    EXPECT_TRUE(allFinite(last));
    // alone, it falls freely: vz = g t
    EXPECT_NEAR(double(last.get<real>(fieldName::velocity)[2]), -9.81 * 0.004, 1e-5);
}

TEST(TinyScene, wallsWithoutFluidRun)
{
    CaseCopy c(testCase("damBreakTiny"), "damBreakTiny");
    writeScene(c, "walls { tank { type box; min (0 0 0); max (0.15 0.1 0.15); layers 2; openTop yes; material water; } }\n");
    ASSERT_EQ(c.blockParticles().exitCode, 0);
    const ParticleFields first = readState(stateFilePath(c.str(), "0"));
    ASSERT_GT(first.count(), 0u);
    const AppResult r = c.sphFsiFoam({"-device", "cpu"});
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    const ParticleFields last = readState(stateFilePath(c.str(), "0.004"));
    EXPECT_EQ(last.count(), first.count());
    EXPECT_TRUE(allFinite(last));
    EXPECT_EQ(r.out.find("removed"), std::string::npos) << r.out;
}
}
