// Error metrics of a sampled curve, selected by type in a sampler dictionary.
//
// Curve metrics compare with the sampler's reference curve (referenceData.H;
// both curves already mapped to the reference's axes: x = time * xScale,
// y = column * yScale):
//   metric { type arrivalTimeRms; minY 1.2; }
//   metric { type valueRms; minX 0.5; maxX 3; }
// Optional filters minX maxX minY maxY select the reference points used.
//
// arrivalTimeRms: for each reference point (X, Y), the sampled arrival
//   x_sim(Y) = the first x at which the sampled y reaches Y (y >= Y), by
//   linear interpolation between the last sample below Y and the first one at
//   or above it (x of the first sample if that one already reaches Y); no time
//   shift. d = x_sim(Y) - X. A Y the sampled curve never reaches is "missed".
// valueRms: d = y_sim(X) - Y with y_sim linearly interpolated at X; an X
//   outside the sampled x range is "missed".
// Both report rms = sqrt(mean d^2) and max = max |d| over the n used points.
// peak: the largest y of the sampled curve and of the reference, each over its
//   points that the filters accept (minX/maxX bound the time window of the
//   first swing, say), and their x. Reports peak, time, reference,
//   referenceTime, relativeError = (peak - reference)/reference,
//   timeError = time - referenceTime, and n (sampled points used); the
//   largest sample itself, not interpolated between samples.
//
// Scalar metrics compare with one number given in the metric dictionary and
// need no reference curve; they analyse the sampled column `column` (default:
// the sampler's first column) against time, unscaled; the filters select the
// samples used (x = time, y = the column):
//   metric { type oscillationPeriod; column displacement_z; period 0.276874; }
// oscillationPeriod: d(t) = y(t) - mean(y) (time-averaged, trapezoidal, over
//   the samples used); its zero crossings by linear interpolation between
//   samples of opposite sign (d >= 0 counts as positive); the period is the
//   mean spacing of successive same-direction crossings (upward and downward
//   together), n the number of such spacings. Each half period between two
//   successive crossings has a peak (the sample of largest |d|, refined by the
//   parabola through it and its neighbours); the amplitude at a peak is half
//   the difference of its y and the previous peak's (peak to peak, free of the
//   mean's offset from the centre line of a decaying oscillation). Reports
//   period, reference, relativeError = (period - reference)/reference,
//   halfPeriods, firstAmplitude, lastAmplitude, amplitudeRatio (last/first:
//   < 1 decay, > 1 growth) and n; the metric file adds one line per half
//   period (time and y of its peak, amplitude). Fewer than two crossings of
//   one direction: period NaN, n 0.
// NaN samples are dropped first.
#pragma once
#include "dictionary/dictionary.H"
#include "referenceData.H"
#include <cstddef>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace sph
{
struct PointFilter
{
    double minX = -std::numeric_limits<double>::infinity(), maxX = std::numeric_limits<double>::infinity();
    double minY = -std::numeric_limits<double>::infinity(), maxY = std::numeric_limits<double>::infinity();
    bool accepts(double x, double y) const { return x >= minX && x <= maxX && y >= minY && y <= maxY; }
};

struct MetricResult
{
    // curve metrics
    double rms = std::numeric_limits<double>::quiet_NaN();
    double max = std::numeric_limits<double>::quiet_NaN();
    std::size_t n = 0, missed = 0;
    // scalar metrics: their named results, in the order metricText writes
    // them (before n), and further lines of the metric file
    std::vector<std::pair<std::string, double>> values;
    std::vector<std::string> details;
};

using MetricFunction = MetricResult (*)(const Curve& sampled, const Curve& reference, const PointFilter& filter);
using ScalarMetricFunction = MetricResult (*)(const Curve& sampled, double reference, const PointFilter& filter);

MetricResult arrivalTimeRms(const Curve& sampled, const Curve& reference, const PointFilter& filter);
MetricResult valueRms(const Curve& sampled, const Curve& reference, const PointFilter& filter);
MetricResult peakValue(const Curve& sampled, const Curve& reference, const PointFilter& filter);
MetricResult oscillationPeriod(const Curve& sampled, double referencePeriod, const PointFilter& filter);

// The zero crossings and half-period peaks oscillationPeriod measures
struct OscillationAnalysis
{
    double mean = std::numeric_limits<double>::quiet_NaN();
    double period = std::numeric_limits<double>::quiet_NaN();
    std::size_t spacings = 0;                  // same-direction crossing spacings averaged
    std::vector<double> upward, downward;      // crossing times
    std::vector<std::pair<double, double>> peaks;  // (time, y) of the peak of each complete half period
    // half peak-to-peak |y_k - y_(k-1)| / 2 at peak k (NaN at the first)
    double amplitude(std::size_t k) const;
};
OscillationAnalysis analyseOscillation(const Curve& sampled);

// curve metrics: type name -> metric
const std::map<std::string, MetricFunction>& metricTypes();

struct ScalarMetricType
{
    ScalarMetricFunction function = nullptr;
    std::string referenceKeyword;  // the keyword of metric{} that holds the reference value
};
// scalar metrics: type name -> metric
const std::map<std::string, ScalarMetricType>& scalarMetricTypes();

struct MetricSpec
{
    std::string type;
    MetricFunction function = nullptr;              // a curve metric, or
    ScalarMetricFunction scalarFunction = nullptr;  // a scalar metric with
    std::string referenceKeyword;                   //   its reference value's keyword,
    double referenceValue = std::numeric_limits<double>::quiet_NaN();  // the value
    std::string column;                             //   and the sampled column ("" = the first)
    PointFilter filter;
    bool needsReferenceCurve() const { return function != nullptr; }
};

// The metric sub-dictionary (keywords checked, type from metricTypes() or
// scalarMetricTypes(); a scalar metric's reference value must be > 0).
MetricSpec readMetricSpec(const Dictionary& metric);

// curve metrics: "rms <v> max <v> n <n> missed <m>";
// scalar metrics: "<name> <v> ... n <n>"
std::string metricText(const MetricResult& r);
// metricText and the details, one per line: the text of a .metric file
std::string metricFileText(const MetricResult& r);
}
