#include "sampling/errorMetric.H"
#include "sampling/probeHistory.H"
#include "syntheticCase.H"
#include <gtest/gtest.h>
#include <cmath>
#include <limits>
#include <sstream>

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

TEST(PeakValue, largestSampleOfEachCurveInTheWindow)
{
    // sampled: peak 4 at x = 2 (the 9 at x = 3 is outside maxX = 2.5); reference:
    // peak 5 at x = 1.5 (the 7 at x = 2.6 is outside too)
    const Curve ref{{0, 1.5, 2, 2.6}, {0, 5, 3, 7}};
    PointFilter f;
    f.maxX = 2.5;
    const MetricResult r = peakValue(parabola(), ref, f);
    ASSERT_EQ(r.values.size(), 6u);
    EXPECT_EQ(r.values[0].first, "peak");
    EXPECT_DOUBLE_EQ(r.values[0].second, 4);
    EXPECT_DOUBLE_EQ(r.values[1].second, 2);
    EXPECT_DOUBLE_EQ(r.values[2].second, 5);
    EXPECT_DOUBLE_EQ(r.values[3].second, 1.5);
    EXPECT_DOUBLE_EQ(r.values[4].second, -0.2);
    EXPECT_DOUBLE_EQ(r.values[5].second, 0.5);
    EXPECT_EQ(r.n, 3u);  // x = 0, 1, 2 (the NaN sample dropped)
    const MetricSpec m = readMetricSpec(Dictionary::parseString("type peak; maxX 2.5;"));
    EXPECT_EQ(m.function(parabola(), ref, m.filter).values[0].second, 4);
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
    EXPECT_NE(e.find("valid choices: arrivalTimeRms oscillationPeriod peak valueRms"), std::string::npos) << e;
    const std::string k = errorOf([] { readMetricSpec(Dictionary::parseString("type valueRms; minYY 1;")); });
    EXPECT_NE(k.find("did you mean 'minY'"), std::string::npos) << k;
}

namespace
{
// y = offset + A exp(-t/tau) sin(2 pi t/T + phase) at t = 0, dt, .. <= tEnd
Curve sine(double T, double dt, double tEnd, double tau = INFINITY, double phase = 0.3, double offset = 0.05)
{
    Curve c;
    for (int k = 0; double(k) * dt <= tEnd + 1e-12; ++k)
    {
        const double t = k * dt;
        c.x.push_back(t);
        c.y.push_back(offset + 0.02 * std::exp(-t / tau) * std::sin(2 * M_PI * t / T + phase));
    }
    return c;
}

double value(const MetricResult& r, const std::string& name)
{
    for (const auto& v : r.values)
        if (v.first == name) return v.second;
    ADD_FAILURE() << "no value " << name;
    return std::numeric_limits<double>::quiet_NaN();
}
}

TEST(OscillationPeriod, sampledSineGivesItsPeriod)
{
    // the tutorial's sampling: a state every 0.01 s over 5 periods of 0.2769 s
    const double T = 0.2769;
    const MetricResult r = oscillationPeriod(sine(T, 0.01, 1.4), 0.276874, PointFilter{});
    EXPECT_NEAR(value(r, "period"), T, 1e-3 * T);
    EXPECT_EQ(value(r, "reference"), 0.276874);
    EXPECT_NEAR(value(r, "relativeError"), (value(r, "period") - 0.276874) / 0.276874, 1e-15);
    // 5.06 periods from phase 0.3: 5 upward and 5 downward crossings (+ one), 8 or more spacings
    EXPECT_GE(r.n, 8u);
    EXPECT_EQ(value(r, "halfPeriods"), 9);
    // constant amplitude 0.02 about the offset 0.05 (peaks refined by parabolas)
    EXPECT_NEAR(value(r, "firstAmplitude"), 0.02, 2e-5);
    EXPECT_NEAR(value(r, "lastAmplitude"), 0.02, 2e-5);
    EXPECT_NEAR(value(r, "amplitudeRatio"), 1, 1e-3);
    ASSERT_EQ(r.details.size(), 3u + 9u);
    EXPECT_EQ(r.details[2], "# time peak amplitude");
    EXPECT_NE(r.details[3].find(" nan"), std::string::npos) << r.details[3];  // no amplitude at the first peak
}

TEST(OscillationPeriod, decayingSineGivesItsPeriodAndShowsTheDecay)
{
    // amplitude down to 1/e over the record: a damped plate, with a mean of the
    // record away from the oscillation's centre line (the early lobes weigh more)
    const double T = 0.25, tau = 1.5;
    const MetricResult r = oscillationPeriod(sine(T, 0.005, 1.5, tau), T, PointFilter{});
    EXPECT_NEAR(value(r, "period"), T, 1e-3 * T);
    EXPECT_LT(std::fabs(value(r, "relativeError")), 1e-3);
    const OscillationAnalysis a = analyseOscillation(sine(T, 0.005, 1.5, tau));
    ASSERT_GE(a.peaks.size(), 10u);
    // the extrema of a decaying sine are T/2 apart, each exp(-T/(2 tau)) the
    // previous one: so are the half peak-to-peak amplitudes
    for (std::size_t k = 2; k < a.peaks.size(); ++k)
        EXPECT_NEAR(a.amplitude(k) / a.amplitude(k - 1), std::exp(-T / (2 * tau)), 1e-3) << "peak " << k;
    for (std::size_t k = 1; k < a.peaks.size(); ++k)
        EXPECT_NEAR(a.peaks[k].first - a.peaks[k - 1].first, T / 2, 1e-3 * T) << "peak " << k;
    const std::size_t last = a.peaks.size() - 1;
    EXPECT_EQ(value(r, "amplitudeRatio"), a.amplitude(last) / a.amplitude(1));
    EXPECT_NEAR(value(r, "amplitudeRatio"), std::exp(-double(last - 1) * T / (2 * tau)), 1e-2);
}

TEST(OscillationPeriod, crossingsAreLinearlyInterpolated)
{
    // a triangle wave about 0 (its mean over the two whole periods):
    // y = 0 1 0 -1 0 1 0 -1 0 at t = 0..8. d >= 0 counts as positive, so the
    // crossings are downward from 0 (t = 2) to -1 and upward from -1 to 0 (t = 4)
    const Curve c{{0, 1, 2, 3, 4, 5, 6, 7, 8}, {0, 1, 0, -1, 0, 1, 0, -1, 0}};
    const OscillationAnalysis a = analyseOscillation(c);
    EXPECT_NEAR(a.mean, 0, 1e-15);
    ASSERT_EQ(a.upward, (std::vector<double>{4, 8}));
    ASSERT_EQ(a.downward, (std::vector<double>{2, 6}));
    EXPECT_EQ(a.spacings, 2u);
    EXPECT_EQ(a.period, 4);
    // three complete half periods (2-4, 4-6, 6-8), peaks -1, 1, -1 at t = 3, 5, 7
    // (the parabola through a corner and its neighbours has its vertex there)
    ASSERT_EQ(a.peaks.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k)
    {
        EXPECT_EQ(a.peaks[k].first, 3 + 2 * double(k));
        EXPECT_EQ(a.peaks[k].second, k == 1 ? 1 : -1);
    }
    EXPECT_TRUE(std::isnan(a.amplitude(0)));
    EXPECT_EQ(a.amplitude(1), 1);
    EXPECT_EQ(a.amplitude(2), 1);
    // a crossing between samples is interpolated: mean (1 - 0.5 - 2 - 2)/4 =
    // -0.875, d from 1.875 to -1.125 between t = 1 and 2: at 1 + 1.875/3
    const OscillationAnalysis b = analyseOscillation(Curve{{0, 1, 2, 3, 4}, {1, 1, -2, -2, -2}});
    EXPECT_DOUBLE_EQ(b.mean, -0.875);
    ASSERT_EQ(b.downward.size(), 1u);
    EXPECT_DOUBLE_EQ(b.downward[0], 1.625);
}

TEST(OscillationPeriod, tooFewCrossingsGiveNaN)
{
    const MetricResult r = oscillationPeriod(Curve{{0, 1, 2}, {0, 1, 0.5}}, 1, PointFilter{});
    EXPECT_TRUE(std::isnan(value(r, "period")));
    EXPECT_EQ(r.n, 0u);
    EXPECT_NE(metricText(r).find("period nan reference 1 "), std::string::npos) << metricText(r);
}

TEST(OscillationPeriod, filterSelectsTheSamples)
{
    // a transient of another period before t = 1 is left out with minX 1
    Curve c = sine(0.5, 0.01, 1);
    const Curve later = sine(0.25, 0.01, 2);
    for (std::size_t k = 0; k < later.x.size(); ++k)
        if (later.x[k] > 1 + 1e-9)
        {
            c.x.push_back(later.x[k]);
            c.y.push_back(later.y[k]);
        }
    PointFilter f;
    f.minX = 1;
    EXPECT_NEAR(value(oscillationPeriod(c, 0.25, f), "period"), 0.25, 1e-3 * 0.25);
}

TEST(OscillationPeriod, readFromTheMetricDictionaryWithAScalarReference)
{
    const MetricSpec m = readMetricSpec(
        Dictionary::parseString("type oscillationPeriod; column displacement_z; period 0.276874; minX 0.1;"));
    EXPECT_FALSE(m.needsReferenceCurve());
    EXPECT_EQ(m.referenceKeyword, "period");
    EXPECT_EQ(m.referenceValue, 0.276874);
    EXPECT_EQ(m.column, "displacement_z");
    EXPECT_EQ(m.filter.minX, 0.1);
    const MetricResult r = m.scalarFunction(sine(0.25, 0.01, 1), m.referenceValue, m.filter);
    EXPECT_EQ(metricText(r).substr(0, 7), "period ");
    EXPECT_NE(metricText(r).find(" reference 0.276874 relativeError "), std::string::npos) << metricText(r);
    EXPECT_EQ(metricFileText(r).substr(0, metricText(r).size() + 1), metricText(r) + "\n");

    const std::string missing = errorOf([] { readMetricSpec(Dictionary::parseString("type oscillationPeriod;", "dict")); });
    EXPECT_NE(missing.find("'period'"), std::string::npos) << missing;
    const std::string bad = errorOf([] { readMetricSpec(Dictionary::parseString("type oscillationPeriod; period -1;")); });
    EXPECT_NE(bad.find("'period'"), std::string::npos) << bad;
    // a curve metric has no scalar reference
    const std::string curve = errorOf([] { readMetricSpec(Dictionary::parseString("type valueRms; period 1;")); });
    EXPECT_NE(curve.find("Unknown keyword"), std::string::npos) << curve;
}

namespace
{
// the solid gate (body 1) of a synthetic case oscillating along z with period T
void writeOscillatingGate(const ScratchDirectory& dir, double T, int states, double dt)
{
    for (int k = 0; k < states; ++k)
    {
        const double t = k * dt;
        writeTime(dir, t, lattice({0.5, 0, 0.01 * std::sin(2 * M_PI * t / T)}, 2, 2, 2, 0.01,
                                  ParticleKind::solid, 1, 100));
    }
}
}

TEST(OscillationPeriod, probeHistoryMeasuresItWithoutAReferenceFile)
{
    ScratchDirectory dir("oscillationPeriod");
    writeOscillatingGate(dir, 0.25, 61, 0.02);
    writeFile(dir, "system/probeHistoryDict",
              "samplers\n{\n    tip { type particle; body gate; position (0.51 0.01 0.01);\n"
              "          metric { type oscillationPeriod; column displacement_z; period 0.25; } }\n}\n");
    ProbeHistoryOptions o;
    o.caseDir = dir.str();
    std::ostringstream log;
    const std::vector<SamplerReport> r = runProbeHistory(o, log);
    ASSERT_EQ(r.size(), 1u);
    ASSERT_TRUE(r[0].hasMetric);
    EXPECT_EQ(r[0].metricType, "oscillationPeriod");
    EXPECT_NEAR(value(r[0].metric, "period"), 0.25, 1e-3 * 0.25);
    EXPECT_EQ(r[0].metricFile, dir / "postProcessing/tip/tip.metric");
    const std::string text = readFile(r[0].metricFile);
    EXPECT_EQ(text.substr(0, 7), "period ");
    EXPECT_NE(text.find("\n# time peak amplitude\n"), std::string::npos) << text;
    // the log line bin/gpuCheck collects
    EXPECT_NE(log.str().find("tip: oscillationPeriod against period 0.25: period "), std::string::npos) << log.str();

    // an unknown column is located at the metric
    writeFile(dir, "system/probeHistoryDict",
              "samplers\n{\n    tip { type particle; body gate; position (0.51 0.01 0.01);\n"
              "          metric { type oscillationPeriod; column displacement_w; period 0.25; } }\n}\n");
    const std::string e = errorOf([&] { runProbeHistory(o, log); });
    EXPECT_NE(e.find("has no column 'displacement_w'"), std::string::npos) << e;
    EXPECT_NE(e.find("probeHistoryDict:4"), std::string::npos) << e;

    // a curve metric still needs its reference
    writeFile(dir, "system/probeHistoryDict",
              "samplers\n{\n    tip { type particle; body gate; position (0.51 0.01 0.01);\n"
              "          metric { type valueRms; } }\n}\n");
    const std::string v = errorOf([&] { runProbeHistory(o, log); });
    EXPECT_NE(v.find("a metric needs a reference { file ...; } to compare with (type valueRms;"), std::string::npos) << v;
}
