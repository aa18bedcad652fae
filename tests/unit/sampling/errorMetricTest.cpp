#include "sampling/errorMetric.H"
#include "syntheticCase.H"
#include <gtest/gtest.h>
#include <cmath>
#include <limits>

using namespace sph;
using namespace sph::test;

namespace
{
// sampled y = x^2 at x = 0, 1, 2, 3, with a NaN sample that must be dropped
Curve parabola()
{
    return Curve{{0, 0.5, 1, 2, 3}, {0, std::numeric_limits<double>::quiet_NaN(), 1, 4, 9}};
}
}

TEST(ArrivalTimeRms, invertsTheSampledCurveWithLinearInterpolation)
{
    // reference (X, Y): Y = 0.5 is below minY and not used;
    // Y = 2.5: arrival 1 + 1.5/3 = 1.5, d = 1.5 - 1.3 = 0.2
    // Y = 4:   arrival 2 (a sample reaches it exactly), d = 2 - 2.4 = -0.4
    // Y = 8:   arrival 2 + 4/5 = 2.8, d = 2.8 - 2.8 = 0
    // Y = 10:  never reached: missed
    const Curve ref{{0.2, 1.3, 2.4, 2.8, 3.5}, {0.5, 2.5, 4, 8, 10}};
    PointFilter f;
    f.minY = 1.2;
    const MetricResult r = arrivalTimeRms(parabola(), ref, f);
    EXPECT_EQ(r.n, 3u);
    EXPECT_EQ(r.missed, 1u);
    EXPECT_NEAR(r.rms, std::sqrt((0.04 + 0.16 + 0) / 3), 1e-12);
    EXPECT_NEAR(r.max, 0.4, 1e-12);
}

TEST(ArrivalTimeRms, aFirstSampleAlreadyAtTheLevelArrivesAtItsTime)
{
    const MetricResult r = arrivalTimeRms(Curve{{1, 2}, {5, 6}}, Curve{{0.5}, {3}}, PointFilter{});
    EXPECT_EQ(r.n, 1u);
    EXPECT_DOUBLE_EQ(r.rms, 0.5);
}

TEST(ValueRms, interpolatesTheSampledValueAtTheReferenceX)
{
    // X = 1.5: y 2.5 vs 2 -> 0.5; X = 3: y 9 vs 10 -> -1; X = 4: outside, missed
    const Curve ref{{1.5, 3, 4}, {2, 10, 16}};
    const MetricResult r = valueRms(parabola(), ref, PointFilter{});
    EXPECT_EQ(r.n, 2u);
    EXPECT_EQ(r.missed, 1u);
    EXPECT_NEAR(r.rms, std::sqrt((0.25 + 1) / 2), 1e-12);
    EXPECT_NEAR(r.max, 1, 1e-12);
}

TEST(ErrorMetric, selectedByTypeWithFiltersAndText)
{
    const MetricSpec m = readMetricSpec(Dictionary::parseString("type valueRms; minX 2; maxX 3.5;"));
    EXPECT_EQ(m.type, "valueRms");
    const MetricResult r = m.function(parabola(), Curve{{1.5, 3, 4}, {2, 10, 16}}, m.filter);
    EXPECT_EQ(r.n, 1u);
    EXPECT_EQ(r.missed, 0u);
    EXPECT_EQ(metricText(r), "rms 1 max 1 n 1 missed 0");

    const std::string e = errorOf([] { readMetricSpec(Dictionary::parseString("type arrivalTime;")); });
    EXPECT_NE(e.find("valid choices: arrivalTimeRms valueRms"), std::string::npos) << e;
    const std::string k = errorOf([] { readMetricSpec(Dictionary::parseString("type valueRms; minYY 1;")); });
    EXPECT_NE(k.find("did you mean 'minY'"), std::string::npos) << k;
}
