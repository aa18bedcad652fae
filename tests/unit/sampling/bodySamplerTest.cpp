#include "sampling/samplerRegistry.H"
#include "syntheticCase.H"
#include <gtest/gtest.h>
#include <cmath>

using namespace sph;
using namespace sph::test;

TEST(BodySampler, centreOfMassBoxAndKineticEnergy)
{
    std::vector<Particle> ps(4);
    ps[0].x = {0, 0, 0};   ps[0].mass = 1; ps[0].body = 1; ps[0].v = {2, 0, 0};
    ps[1].x = {0.4, 0.2, -0.1}; ps[1].mass = 3; ps[1].body = 1; ps[1].v = {0, 1, 1};
    ps[2].x = {9, 9, 9};   ps[2].mass = 5; ps[2].body = 0; ps[2].v = {7, 7, 7};  // other body
    ps[3].x = {0.1, 0.4, 0.3}; ps[3].mass = 4; ps[3].body = 1;
    SampledState s;
    s.path = "mem";
    s.fields = makeFields(ps);
    s.meta = syntheticMetadata(0);
    auto b = newSampler("gate", Dictionary::parseString("type body; body gate;"));
    b->start(s);
    const std::vector<double> r = b->sample(s);
    ASSERT_EQ(r.size(), 11u);
    ASSERT_EQ(b->columns()[0], "centreOfMass_x");
    // centre: (1*0 + 3*0.4 + 4*0.1)/8, (3*0.2 + 4*0.4)/8, (-0.3 + 1.2)/8
    EXPECT_NEAR(r[0], 1.6 / 8, 1e-7);
    EXPECT_NEAR(r[1], 2.2 / 8, 1e-7);
    EXPECT_NEAR(r[2], 0.9 / 8, 1e-7);
    EXPECT_FLOAT_EQ(r[3], 0.0f);
    EXPECT_FLOAT_EQ(r[5], -0.1f);
    EXPECT_FLOAT_EQ(r[6], 0.4f);
    EXPECT_FLOAT_EQ(r[7], 0.4f);
    EXPECT_FLOAT_EQ(r[8], 0.3f);
    EXPECT_EQ(r[9], 0.5 * 1 * 4 + 0.5 * 3 * 2);  // kinetic energy
    EXPECT_EQ(r[10], 8);
}

TEST(BodySampler, misspelledKeywordSaysDidYouMean)
{
    const std::string e = errorOf([] { newSampler("gate", Dictionary::parseString("type body; bdy gate;", "dict")); });
    EXPECT_NE(e.find("'bdy'"), std::string::npos) << e;
    EXPECT_NE(e.find("did you mean 'body'"), std::string::npos) << e;
    EXPECT_NE(e.find("dict:1"), std::string::npos) << e;
}

namespace
{
const char* const properties = R"(materials
{
    water { type fluid; rho 1000; c0 20; }
    steel { type solid; rho 1000; E 2e6; nu 0.3975; }
}
)";

// particles 0, 1 of the solid gate (material steel) and 2 of the fluid column,
// with the solid solver's fields: "material" and deviatoricStress (xx yy zz xy yz xz)
SampledState stressedState(const ScratchDirectory& dir, bool withStress)
{
    std::vector<Particle> ps(3);
    ps[0].body = 1; ps[0].kind = ParticleKind::solid; ps[0].mass = 2; ps[0].density = 1000; ps[0].pressure = 200;
    ps[0].v = {0, 0, 3};
    ps[1].body = 1; ps[1].kind = ParticleKind::solid; ps[1].mass = 1; ps[1].density = 1250; ps[1].pressure = -100;
    ps[2].body = 0; ps[2].mass = 5; ps[2].pressure = 1e6; ps[2].v = {1, 0, 0};
    SampledState s;
    s.path = dir / "0.5/particles.h5";
    s.caseDir = dir.str();
    s.fields = makeFields(ps);
    std::int32_t* material = s.fields.add<std::int32_t>(fieldName::material);
    material[0] = material[1] = 1;
    material[2] = 0;
    if (withStress)
    {
        real* S = s.fields.add<real>("deviatoricStress", 6);
        const double values[3][6] = {{100, -50, -50, 30, 0, 10}, {0, 0, 0, -40, 0, 0}, {1e6, 1e6, 1e6, 1e6, 1e6, 1e6}};
        for (int i = 0; i < 3; ++i)
            for (int k = 0; k < 6; ++k) S[k * 3 + i] = real(values[i][k]);
    }
    s.meta = syntheticMetadata(0.5);
    s.meta.attributes["materials"] = "water steel";
    return s;
}
}

TEST(BodySampler, solidBodyAddsStrainAndTotalEnergy)
{
    ScratchDirectory dir("bodyStrainEnergy");
    writeFile(dir, "constant/physicalProperties", properties);
    const SampledState s = stressedState(dir, true);
    auto b = newSampler("gate", Dictionary::parseString("type body; body gate;"));
    b->start(s);
    const std::vector<std::string> c = b->columns();
    ASSERT_EQ(c.size(), 15u);
    EXPECT_EQ(c[11], "strainEnergy");
    EXPECT_EQ(c[12], "totalEnergy");
    EXPECT_EQ(c[13], "deviatoricEnergy");
    EXPECT_EQ(c[14], "volumetricEnergy");
    const std::vector<double> r = b->sample(s);
    ASSERT_EQ(r.size(), 15u);
    const double E = 2e6, nu = 0.3975;
    const double K = E / (3 * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
    // S:S = 100^2 + 50^2 + 50^2 + 2 (30^2 + 10^2) = 17000 and 2 * 40^2 = 3200; V = m/rho
    const double deviatoric = 2.0 / 1000 * 17000 / (4 * mu) + 1.0 / 1250 * 3200 / (4 * mu);
    const double volumetric = 2.0 / 1000 * 200.0 * 200 / (2 * K) + 1.0 / 1250 * 100.0 * 100 / (2 * K);
    const double strain = deviatoric + volumetric;
    EXPECT_NEAR(r[11], strain, 1e-12 * strain);
    EXPECT_EQ(r[9], 0.5 * 2 * 9);  // kinetic energy of the gate alone
    EXPECT_NEAR(r[12], 9 + strain, 1e-12 * (9 + strain));
    EXPECT_NEAR(r[13], deviatoric, 1e-12 * deviatoric);
    EXPECT_NEAR(r[14], volumetric, 1e-12 * volumetric);
    const std::vector<std::string> d = b->description();
    ASSERT_EQ(d.size(), 4u);
    EXPECT_NE(d[1].find("of material steel"), std::string::npos) << d[1];
    EXPECT_NE(d[2].find("no gravitational potential"), std::string::npos) << d[2];
}

TEST(BodySampler, strainEnergyIsNaNWithoutTheStressField)
{
    ScratchDirectory dir("bodyStrainEnergyNaN");
    writeFile(dir, "constant/physicalProperties", properties);
    auto b = newSampler("gate", Dictionary::parseString("type body; body gate;"));
    b->start(stressedState(dir, false));
    const std::vector<double> r = b->sample(stressedState(dir, false));
    ASSERT_EQ(r.size(), 15u);
    EXPECT_EQ(r[9], 9);
    for (int k = 11; k < 15; ++k) EXPECT_TRUE(std::isnan(r[k])) << k;
}

TEST(BodySampler, fluidBodyKeepsItsColumns)
{
    ScratchDirectory dir("bodyStrainEnergyFluid");
    writeFile(dir, "constant/physicalProperties", properties);
    auto b = newSampler("column", Dictionary::parseString("type body; body column;"));
    const SampledState s = stressedState(dir, true);
    b->start(s);
    EXPECT_EQ(b->columns().size(), 11u);
    const std::vector<double> r = b->sample(s);
    ASSERT_EQ(r.size(), 11u);
    EXPECT_EQ(r[9], 0.5 * 5);
}

TEST(BodySampler, solidMaterialErrorsAreLocated)
{
    ScratchDirectory dir("bodyStrainEnergyErrors");
    auto b = newSampler("gate", Dictionary::parseString("type body; body gate;"));
    writeFile(dir, "constant/physicalProperties", "materials\n{\n    water { type fluid; rho 1000; c0 20; }\n}\n");
    std::string e = errorOf([&] { b->start(stressedState(dir, true)); });
    EXPECT_NE(e.find("needs the material 'steel' of solid body 'gate'"), std::string::npos) << e;

    writeFile(dir, "constant/physicalProperties",
              "materials\n{\n    water { type fluid; rho 1000; c0 20; }\n    steel { type solid; rho 1000; nu 0.3; }\n}\n");
    e = errorOf([&] { b->start(stressedState(dir, true)); });
    EXPECT_NE(e.find("'E'"), std::string::npos) << e;
    EXPECT_NE(e.find("physicalProperties:4"), std::string::npos) << e;

    writeFile(dir, "constant/physicalProperties",
              "materials\n{\n    water { type fluid; rho 1000; c0 20; }\n    steel { type fluid; rho 1000; c0 5; }\n}\n");
    e = errorOf([&] { b->start(stressedState(dir, true)); });
    EXPECT_NE(e.find("must be of type solid"), std::string::npos) << e;
}

