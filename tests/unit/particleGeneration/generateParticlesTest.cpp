// Particle generation from plain specs: exact counts, precedence, tags,
// hydrostatic initial state, and each geometry error with its location.
#include "particleGeneration/generateParticles.H"
#include <gtest/gtest.h>
#include <cmath>

using namespace sph;

namespace
{
const SourceLocation at(int line) { return {"case/system/blockParticlesDict", line, line + 3}; }

BlockParticlesSpec baseSpec(double dp = 0.1)
{
    BlockParticlesSpec s;
    s.dp = dp;
    s.dpWhere = at(1);
    s.domain = Box{Point(-1, -1, -1), Point(2, 2, 2)};
    s.materials.push_back(MaterialSpec{"water", MaterialType::fluid, 1000, 20, 1e-3, 0, 0, {"case/constant/physicalProperties", 20, 25}});
    s.materials.push_back(MaterialSpec{"rubber", MaterialType::solid, 1100, 0, 0, 12e6, 0.45, {"case/constant/physicalProperties", 26, 30}});
    return s;
}

FluidBlockSpec fluid(const std::string& name, Point lo, Point hi, int line = 10)
{
    return FluidBlockSpec{name, Box{lo, hi}, "water", at(line), at(line + 1)};
}

SolidBlockSpec solid(const std::string& name, Point lo, Point hi, int line = 30)
{
    SolidBlockSpec s;
    s.name = name;
    s.box = Box{lo, hi};
    s.material = "rubber";
    s.where = at(line);
    s.materialWhere = at(line + 1);
    return s;
}

WallBlockSpec tank(int layers, bool openTop)
{
    WallBlockSpec w;
    w.name = "tank";
    w.inner = Box{Point(0, 0, 0), Point(1, 1, 1)};
    w.layers = layers;
    w.openTop = openTop;
    w.where = at(20);
    return w;
}

std::size_t countKind(const GeneratedCase& g, ParticleKind k)
{
    const auto* kind = g.particles.get<std::int8_t>(fieldName::kind);
    std::size_t n = 0;
    for (std::size_t i = 0; i < g.particles.count(); ++i) n += kind[i] == std::int8_t(k);
    return n;
}

Point position(const GeneratedCase& g, std::size_t i)
{
    const real* x = g.particles.get<real>(fieldName::position);
    const std::size_t n = g.particles.count();
    return Point(x[i], x[n + i], x[2 * n + i]);
}

// FatalError from generateParticles, or a test failure
FatalError errorOf(const BlockParticlesSpec& s)
{
    try { generateParticles(s); }
    catch (const FatalError& e) { return e; }
    ADD_FAILURE() << "expected a FatalError";
    return FatalError("", "");
}

void expectError(const BlockParticlesSpec& s, const SourceLocation& where, const std::string& words)
{
    const FatalError e = errorOf(s);
    EXPECT_EQ(e.title(), "Bad geometry");
    EXPECT_EQ(e.where().file, where.file);
    EXPECT_EQ(e.where().firstLine, where.firstLine);
    EXPECT_NE(e.message().find(words), std::string::npos) << e.message();
}
}

TEST(GenerateParticles, fluidBoxFillsLatticeHalfSpacingInside)
{
    BlockParticlesSpec s = baseSpec();
    s.fluids.push_back(fluid("column", Point(0, 0, 0), Point(1, 0.5, 0.3)));
    const GeneratedCase g = generateParticles(s);
    ASSERT_EQ(g.particles.count(), 10u * 5u * 3u);
    ASSERT_EQ(g.bodies.size(), 1u);
    EXPECT_EQ(g.bodies[0].particles, 150u);
    EXPECT_EQ(g.bodies[0].kind, ParticleKind::fluid);
    const Point first = position(g, 0), second = position(g, 1), last = position(g, 149);
    EXPECT_NEAR(first.x, 0.05, 1e-6);
    EXPECT_NEAR(first.y, 0.05, 1e-6);
    EXPECT_NEAR(first.z, 0.05, 1e-6);
    EXPECT_NEAR(second.x, 0.15, 1e-6);  // x fastest
    EXPECT_NEAR(last.x, 0.95, 1e-6);
    EXPECT_NEAR(last.y, 0.45, 1e-6);
    EXPECT_NEAR(last.z, 0.25, 1e-6);
    const auto* id = g.particles.get<std::int64_t>(fieldName::id);
    const auto* mass = g.particles.get<real>(fieldName::mass);
    const auto* body = g.particles.get<std::int32_t>(fieldName::body);
    const auto* mat = g.particles.get<std::int32_t>(fieldName::material);
    const auto* tag = g.particles.get<std::int32_t>(fieldName::tag);
    const real* v = g.particles.get<real>(fieldName::velocity);
    for (std::size_t i = 0; i < 150; ++i)
    {
        EXPECT_EQ(id[i], std::int64_t(i));
        EXPECT_NEAR(mass[i], 1.0, 1e-5);  // 1000 * 0.1^3
        EXPECT_EQ(body[i], 0);
        EXPECT_EQ(mat[i], 0);
        EXPECT_EQ(tag[i], 0);
        EXPECT_EQ(v[i], 0);
    }
    EXPECT_FALSE(g.particles.has(tractionStressFieldName));
    EXPECT_TRUE(g.warnings.empty());
}

TEST(GenerateParticles, closedTankHasLayersOnAllSixFaces)
{
    BlockParticlesSpec s = baseSpec();
    s.walls.push_back(tank(3, false));
    s.walls.back().material = "water";
    const GeneratedCase g = generateParticles(s);
    EXPECT_EQ(g.particles.count(), 16u * 16u * 16u - 10u * 10u * 10u);
    double xmin = 9, zmax = -9;
    for (std::size_t i = 0; i < g.particles.count(); ++i)
    {
        xmin = std::fmin(xmin, position(g, i).x);
        zmax = std::fmax(zmax, position(g, i).z);
    }
    EXPECT_NEAR(xmin, -0.25, 1e-6);  // dp/2, 3dp/2, 5dp/2 outside the inner face
    EXPECT_NEAR(zmax, 1.25, 1e-6);
    const real* rho = g.particles.get<real>(fieldName::density);
    const real* p = g.particles.get<real>(fieldName::pressure);
    EXPECT_EQ(rho[0], real(1000));
    EXPECT_EQ(p[0], real(0));
}

TEST(GenerateParticles, openTopTankHasNoLayersAboveAndFluidStaysWhole)
{
    BlockParticlesSpec s = baseSpec();
    s.fluids.push_back(fluid("water", Point(0, 0, 0), Point(1, 1, 0.5)));
    s.walls.push_back(tank(3, true));
    const GeneratedCase g = generateParticles(s);
    EXPECT_EQ(countKind(g, ParticleKind::fluid), 500u);
    EXPECT_EQ(countKind(g, ParticleKind::wall), 16u * 16u * 13u - 10u * 10u * 10u);
    ASSERT_EQ(g.bodies.size(), 2u);
    EXPECT_EQ(g.bodies[1].name, "tank");
    EXPECT_EQ(g.bodies[1].kind, ParticleKind::wall);
    EXPECT_EQ(g.bodies[1].material, 0);  // taken from the first fluid block
    for (std::size_t i = 0; i < g.particles.count(); ++i) EXPECT_LT(position(g, i).z, 1.0);
}

TEST(GenerateParticles, defaultWallLayersFillTheKernelSupport)
{
    const WallBlockSpec w = tank(0, false);
    EXPECT_EQ(wallLayers(w, 1.3), 3);
    EXPECT_EQ(wallLayers(w, 1.5), 3);
    EXPECT_EQ(wallLayers(w, 2.0), 4);
    EXPECT_EQ(wallLayers(tank(5, false), 1.3), 5);
}

TEST(GenerateParticles, wallRemovesFluidInsideItsLayers)
{
    BlockParticlesSpec s = baseSpec();
    s.fluids.push_back(fluid("water", Point(-0.2, 0, 0), Point(1, 1, 1)));
    s.walls.push_back(tank(3, false));
    const GeneratedCase g = generateParticles(s);
    EXPECT_EQ(countKind(g, ParticleKind::fluid), 1000u);
    EXPECT_EQ(countKind(g, ParticleKind::wall), 16u * 16u * 16u - 1000u);
}

TEST(GenerateParticles, solidRemovesFluidAtItsSites)
{
    BlockParticlesSpec s = baseSpec();
    s.fluids.push_back(fluid("water", Point(0, 0, 0), Point(1, 1, 1)));
    s.solids.push_back(solid("gate", Point(0.4, 0, 0), Point(0.6, 0.5, 1)));
    const GeneratedCase g = generateParticles(s);
    EXPECT_EQ(countKind(g, ParticleKind::solid), 2u * 5u * 10u);
    EXPECT_EQ(countKind(g, ParticleKind::fluid), 1000u - 100u);
    ASSERT_EQ(g.bodies.size(), 2u);
    EXPECT_EQ(g.bodies[1].name, "gate");
    EXPECT_EQ(g.bodies[1].material, 1);
    const auto* kind = g.particles.get<std::int8_t>(fieldName::kind);
    const Box gate{Point(0.4, 0, 0), Point(0.6, 0.5, 1)};
    for (std::size_t i = 0; i < g.particles.count(); ++i)
        if (kind[i] == std::int8_t(ParticleKind::fluid))
        {
            EXPECT_FALSE(gate.containsOpen(position(g, i), 1e-7));
        }
    const auto* mass = g.particles.get<real>(fieldName::mass);
    EXPECT_NEAR(mass[g.particles.count() - 1], 1.1, 1e-5);  // 1100 * 0.1^3
}

TEST(GenerateParticles, earlierFluidBlockKeepsSharedSites)
{
    BlockParticlesSpec s = baseSpec();
    s.fluids.push_back(fluid("a", Point(0, 0, 0), Point(1, 1, 1)));
    s.fluids.push_back(fluid("b", Point(0.5, 0, 0), Point(1.5, 1, 1)));
    const GeneratedCase g = generateParticles(s);
    EXPECT_EQ(g.bodies[0].particles, 1000u);
    EXPECT_EQ(g.bodies[1].particles, 500u);
}

TEST(GenerateParticles, voidRemovesOneLatticeLineFromSolid)
{
    BlockParticlesSpec s = baseSpec();
    s.solids.push_back(solid("plate", Point(0, 0, 0), Point(1, 0.2, 0.1)));
    s.voids.push_back(VoidSpec{"crack", Box{Point(0.5, 0.14, 0), Point(1, 0.16, 0.1)}, at(40)});
    const GeneratedCase g = generateParticles(s);
    EXPECT_EQ(g.particles.count(), 20u - 5u);
    ASSERT_EQ(g.voids.size(), 1u);
    EXPECT_EQ(g.voids[0].removed, 5u);
    for (std::size_t i = 0; i < g.particles.count(); ++i)
    {
        const Point p = position(g, i);
        EXPECT_FALSE(p.x > 0.5 && std::fabs(p.y - 0.15) < 1e-6);
    }
}

TEST(GenerateParticles, clampedAndTractionZonesTagSolidParticles)
{
    BlockParticlesSpec s = baseSpec();
    SolidBlockSpec gate = solid("gate", Point(0, 0, 0), Point(0.2, 1, 0.1));
    gate.clamped.push_back(ZoneSpec{"clamped", Box{Point(0, 0.9, 0), Point(0.2, 1, 0.1)}, at(50)});
    gate.traction.push_back(TractionZoneSpec{"bottom", Box{Point(0, 0, 0), Point(0.2, 0.1, 0.1)}, {0, 1e6, 0}, 0.01, at(55)});
    s.solids.push_back(gate);
    const GeneratedCase g = generateParticles(s);
    ASSERT_EQ(g.particles.count(), 20u);
    const auto* tag = g.particles.get<std::int32_t>(fieldName::tag);
    const real* ts = g.particles.get<real>(tractionStressFieldName);
    std::size_t clamped = 0, loaded = 0;
    for (std::size_t i = 0; i < 20; ++i)
    {
        const Point p = position(g, i);
        const bool top = std::fabs(p.y - 0.95) < 1e-6, bottom = std::fabs(p.y - 0.05) < 1e-6;
        EXPECT_EQ(bool(tag[i] & tagClamped), top);
        EXPECT_EQ(bool(tag[i] & tagTraction), bottom);
        EXPECT_EQ(ts[20 + i], bottom ? real(1e6) : real(0));
        EXPECT_EQ(ts[i], real(0));
        clamped += top;
        loaded += bottom;
    }
    EXPECT_EQ(clamped, 2u);
    EXPECT_EQ(loaded, 2u);
    EXPECT_EQ(g.bodies[0].clamped, 2u);
    ASSERT_EQ(g.bodies[0].traction.size(), 1u);
    EXPECT_EQ(g.bodies[0].traction[0].particles, 2u);
    EXPECT_EQ(g.bodies[0].traction[0].rampTime, 0.01);
    EXPECT_EQ(g.bodies[0].traction[0].stress[1], 1e6);
}

TEST(GenerateParticles, probeTagsNearestParticleOfItsBody)
{
    BlockParticlesSpec s = baseSpec();
    s.fluids.push_back(fluid("water", Point(0, 0, 0), Point(1, 1, 1)));
    s.solids.push_back(solid("gate", Point(1, 0, 0), Point(1.2, 1, 1)));
    s.probes.push_back(ProbeSpec{"tip", Point(0.97, 0.12, 0.07), "gate", at(60), at(61)});
    const GeneratedCase g = generateParticles(s);
    ASSERT_EQ(g.probes.size(), 1u);
    const ProbeInfo& pr = g.probes[0];
    EXPECT_EQ(pr.body, 1);
    EXPECT_NEAR(pr.position.x, 1.05, 1e-9);  // nearest gate particle, not the nearer fluid one
    EXPECT_NEAR(pr.position.y, 0.15, 1e-9);
    EXPECT_NEAR(pr.position.z, 0.05, 1e-9);
    const auto* tag = g.particles.get<std::int32_t>(fieldName::tag);
    const auto* id = g.particles.get<std::int64_t>(fieldName::id);
    std::size_t tagged = 0;
    for (std::size_t i = 0; i < g.particles.count(); ++i)
        if (tag[i] & tagProbe)
        {
            ++tagged;
            EXPECT_EQ(id[i], pr.particleId);
            EXPECT_NEAR(position(g, i).x, 1.05, 1e-6);
        }
    EXPECT_EQ(tagged, 1u);
}

TEST(GenerateParticles, fluidStartsHydrostaticWithTaitDensity)
{
    BlockParticlesSpec s = baseSpec();
    s.gravity = Point(0, 0, -9.81);
    s.fluids.push_back(fluid("water", Point(0, 0, 0), Point(1, 1, 0.5)));
    s.walls.push_back(tank(3, true));
    const GeneratedCase g = generateParticles(s);
    const real* p = g.particles.get<real>(fieldName::pressure);
    const real* rho = g.particles.get<real>(fieldName::density);
    const auto* kind = g.particles.get<std::int8_t>(fieldName::kind);
    const double p0 = 20.0 * 20.0 * 1000.0 / 7.0;
    for (std::size_t i = 0; i < g.particles.count(); ++i)
    {
        const double z = position(g, i).z;
        if (kind[i] == std::int8_t(ParticleKind::fluid))
        {
            const double pe = 1000 * 9.81 * (0.5 - z);
            EXPECT_NEAR(p[i], pe, 1e-5 * pe);
            EXPECT_NEAR(rho[i], 1000 * std::pow(pe / p0 + 1, 1.0 / 7.0), 1e-4);
        }
        else
        {
            EXPECT_EQ(p[i], real(0));
            EXPECT_EQ(rho[i], real(1000));
        }
    }
    // bottom particle: z = 0.05, p = 1000*9.81*0.45 = 4414.5 Pa
    EXPECT_NEAR(p[0], 4414.5, 1e-2);
    EXPECT_NEAR(rho[0], 1000 * std::pow(4414.5 / p0 + 1, 1.0 / 7.0), 1e-4);
}

TEST(GenerateParticles, hydrostaticDepthFollowsGravityDirection)
{
    BlockParticlesSpec s = baseSpec();
    s.gravity = Point(-2, 0, 0);  // "up" is +x
    s.fluids.push_back(fluid("water", Point(0, 0, 0), Point(1, 0.1, 0.1)));
    const GeneratedCase g = generateParticles(s);
    const real* p = g.particles.get<real>(fieldName::pressure);
    for (std::size_t i = 0; i < g.particles.count(); ++i)
        EXPECT_NEAR(p[i], 1000 * 2 * (1 - position(g, i).x), 1e-3);
}

TEST(GenerateParticles, particlesOutsideDomainAreRemovedAndCounted)
{
    BlockParticlesSpec s = baseSpec();
    s.domain = Box{Point(-0.2, -0.2, -0.2), Point(1.2, 1.2, 1.2)};
    s.fluids.push_back(fluid("water", Point(0, 0, 0), Point(1.5, 1, 1)));
    s.walls.push_back(tank(3, true));
    s.walls.back().inner.max.x = 1.5;
    s.walls.back().inner.max.z = 1;
    const GeneratedCase g = generateParticles(s);
    EXPECT_EQ(g.bodies[0].particles, 12u * 10u * 10u);
    EXPECT_EQ(g.bodies[0].removedOutsideDomain, 3u * 10u * 10u);
    // walls: 2 of the 3 layers fit below and beside; on +x nothing is inside
    EXPECT_EQ(g.bodies[1].particles + g.bodies[1].removedOutsideDomain, 21u * 16u * 13u - 15u * 10u * 10u);
    EXPECT_EQ(g.bodies[1].particles, 14u * 14u * 12u - 12u * 10u * 10u);
    // the wall cut by the domain is warned about (the fluid block is not: it is counted)
    std::size_t wallWarnings = 0;
    for (const std::string& w : g.warnings)
        if (w.find("lie outside the domain") != std::string::npos)
        {
            ++wallWarnings;
            EXPECT_NE(w.find(std::to_string(g.bodies[1].removedOutsideDomain) + " of its particles"), std::string::npos)
                << w;
        }
    EXPECT_EQ(wallWarnings, 1u);
}

TEST(GenerateParticles, inexactBlockSizeIsWarned)
{
    BlockParticlesSpec s = baseSpec();
    s.fluids.push_back(fluid("water", Point(0, 0, 0), Point(1.04, 1, 1)));
    const GeneratedCase g = generateParticles(s);
    EXPECT_EQ(g.particles.count(), 1000u);
    ASSERT_EQ(g.warnings.size(), 1u);
    EXPECT_NE(g.warnings[0].find("fluid block 'water'"), std::string::npos);
}

// ---- errors ----------------------------------------------------------------

TEST(GenerateParticlesErrors, nonPositiveDp)
{
    BlockParticlesSpec s = baseSpec(0);
    s.fluids.push_back(fluid("water", Point(0, 0, 0), Point(1, 1, 1)));
    expectError(s, s.dpWhere, "'dp'");
    s.dp = -0.1;
    expectError(s, s.dpWhere, "> 0");
}

TEST(GenerateParticlesErrors, minNotBelowMax)
{
    BlockParticlesSpec s = baseSpec();
    s.fluids.push_back(fluid("water", Point(0, 0, 0), Point(1, 0, 1), 12));
    expectError(s, at(12), "fluid block 'water': 'min' (0 0 0) must be below 'max' (1 0 1)");
}

TEST(GenerateParticlesErrors, blockOutsideDomain)
{
    BlockParticlesSpec s = baseSpec();
    s.solids.push_back(solid("gate", Point(3, 0, 0), Point(3.2, 1, 1), 33));
    expectError(s, at(33), "solid block 'gate' (3 0 0) - (3.2 1 1) lies outside the domain");
}

TEST(GenerateParticlesErrors, unknownOrWrongMaterial)
{
    BlockParticlesSpec s = baseSpec();
    s.fluids.push_back(fluid("water", Point(0, 0, 0), Point(1, 1, 1), 12));
    s.fluids[0].material = "watr";
    expectError(s, at(13), "unknown 'material' watr; fluid materials in constant/physicalProperties: water");
    s.fluids[0].material = "rubber";
    expectError(s, at(13), "'material' rubber is not a fluid material");
}

TEST(GenerateParticlesErrors, fluidMaterialNeedsSoundSpeed)
{
    BlockParticlesSpec s = baseSpec();
    s.materials[0].c0 = 0;
    s.fluids.push_back(fluid("water", Point(0, 0, 0), Point(1, 1, 1)));
    const FatalError e = errorOf(s);
    EXPECT_EQ(e.where().file, "case/constant/physicalProperties");
    EXPECT_EQ(e.where().firstLine, 20);
    EXPECT_NE(e.message().find("'c0'"), std::string::npos);
}

TEST(GenerateParticlesErrors, bodyWithNoParticles)
{
    BlockParticlesSpec s = baseSpec();
    s.fluids.push_back(fluid("water", Point(0, 0, 0), Point(0.2, 0.2, 0.2), 12));
    s.solids.push_back(solid("block", Point(0, 0, 0), Point(0.2, 0.2, 0.2), 30));
    expectError(s, at(12), "fluid block 'water' has no particles");
    BlockParticlesSpec thin = baseSpec();
    thin.solids.push_back(solid("sheet", Point(0, 0, 0), Point(1, 1, 0.04), 30));
    expectError(thin, at(30), "thinner than dp");
}

TEST(GenerateParticlesErrors, overlappingSolids)
{
    BlockParticlesSpec s = baseSpec();
    s.solids.push_back(solid("a", Point(0, 0, 0), Point(0.5, 0.5, 0.5), 30));
    s.solids.push_back(solid("b", Point(0.4, 0.4, 0.4), Point(1, 1, 1), 40));
    expectError(s, at(40), "solid block 'b' overlaps solid block 'a'");
    s.solids[1].box.min = Point(0.5, 0, 0);  // touching faces only: fine
    EXPECT_NO_THROW(generateParticles(s));
}

TEST(GenerateParticlesErrors, emptyZoneAndOverlappingTraction)
{
    BlockParticlesSpec s = baseSpec();
    SolidBlockSpec gate = solid("gate", Point(0, 0, 0), Point(0.2, 1, 0.1));
    gate.clamped.push_back(ZoneSpec{"clamped", Box{Point(0, 1.5, 0), Point(0.2, 1.6, 0.1)}, at(50)});
    s.solids.push_back(gate);
    expectError(s, at(50), "clamped zone 'clamped' of solid block 'gate'");
    s.solids[0].clamped.clear();
    s.solids[0].traction.push_back(TractionZoneSpec{"a", Box{Point(0, 0, 0), Point(0.2, 0.2, 0.1)}, {0, 1, 0}, 0, at(55)});
    s.solids[0].traction.push_back(TractionZoneSpec{"b", Box{Point(0, 0.1, 0), Point(0.2, 0.3, 0.1)}, {0, 1, 0}, 0, at(60)});
    expectError(s, at(60), "traction zones must not overlap");
}

TEST(GenerateParticlesErrors, probeOfUnknownBody)
{
    BlockParticlesSpec s = baseSpec();
    s.fluids.push_back(fluid("water", Point(0, 0, 0), Point(1, 1, 1)));
    s.probes.push_back(ProbeSpec{"tip", Point(0, 0, 0), "gaet", at(60), at(61)});
    expectError(s, at(61), "unknown 'body' gaet; bodies: water");
}

TEST(GenerateParticlesErrors, absurdParticleCountIsRefusedBeforeAllocating)
{
    BlockParticlesSpec s = baseSpec(1e-4);
    s.fluids.push_back(fluid("water", Point(0, 0, 0), Point(1, 1, 1), 12));
    expectError(s, at(12), "more than 2e9");
}
