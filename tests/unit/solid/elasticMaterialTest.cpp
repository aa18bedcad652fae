// Elastic moduli and the linear equation of state of the solid (section 3.2).
#include "solid/checkedElasticMaterial.H"
#include "solid/elasticMaterial.H"
#include <gtest/gtest.h>
#include <cmath>
#include <type_traits>

using namespace sph;

namespace
{
// 1 - 2 nu and rho/rho0 - 1 cancel digits: relative tolerance of the build's precision
const double rel = std::is_same<real, float>::value ? 1e-5 : 1e-13;
}

TEST(ElasticMaterial, ModuliFromYoungsModulusAndPoissonRatio)
{
    const ElasticMaterial m = ElasticMaterial::from(12e6, 0.45, 1100);  // the paper's rubber gate
    EXPECT_NEAR(m.K, 4e7, 4e7 * rel);  // E / (3 (1 - 2 nu))
    EXPECT_NEAR(m.mu, 12e6 / 2.9, 12e6 / 2.9 * rel);
    const double cK = std::sqrt(4e7 / 1100.0), cL = std::sqrt((4e7 + 4.0 / 3.0 * 12e6 / 2.9) / 1100.0);
    EXPECT_NEAR(m.bulkSoundSpeed(), cK, cK * rel);
    EXPECT_NEAR(m.longitudinalWaveSpeed(), cL, cL * rel);
}

TEST(ElasticMaterial, LinearEquationOfState)
{
    const ElasticMaterial m = ElasticMaterial::from(3e9, 0.25, 2000);  // K = 2e9
    EXPECT_EQ(m.pressure(2000), real(0));
    EXPECT_NEAR(m.pressure(2002), 2e6, 2e6 * 10 * rel);
    EXPECT_LT(m.pressure(1990), 0);
}

TEST(ElasticMaterial, CheckedConstructionRejectsBadInput)
{
    EXPECT_NO_THROW(checkedElasticMaterial(1e9, 0.3, 2500, "glass"));
    EXPECT_THROW(checkedElasticMaterial(1e9, 0.5, 2500, "glass"), FatalError);
    EXPECT_THROW(checkedElasticMaterial(1e9, 0.6, 2500, "glass"), FatalError);
    EXPECT_THROW(checkedElasticMaterial(1e9, -1.0, 2500, "glass"), FatalError);
    EXPECT_THROW(checkedElasticMaterial(0, 0.3, 2500, "glass"), FatalError);
    EXPECT_THROW(checkedElasticMaterial(1e9, 0.3, -1, "glass"), FatalError);
    try
    {
        checkedElasticMaterial(1e9, 0.5, 2500, "glass", SourceLocation{"constant/physicalProperties", 12, 16});
        FAIL();
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(e.message().find("glass"), std::string::npos);
        EXPECT_NE(e.message().find("nu"), std::string::npos);
        EXPECT_EQ(e.where().firstLine, 12);
    }
}
