// Error metrics of a sampled curve against a reference curve (both already
// mapped to the reference's axes: x = time * xScale, y = column * yScale),
// selected by type in a sampler dictionary:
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
// NaN samples are dropped first.
#pragma once
#include "dictionary/dictionary.H"
#include "referenceData.H"
#include <cstddef>
#include <limits>
#include <map>
#include <string>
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
    double rms = std::numeric_limits<double>::quiet_NaN();
    double max = std::numeric_limits<double>::quiet_NaN();
    std::size_t n = 0, missed = 0;
};

using MetricFunction = MetricResult (*)(const Curve& sampled, const Curve& reference, const PointFilter& filter);

MetricResult arrivalTimeRms(const Curve& sampled, const Curve& reference, const PointFilter& filter);
MetricResult valueRms(const Curve& sampled, const Curve& reference, const PointFilter& filter);

// type name -> metric
const std::map<std::string, MetricFunction>& metricTypes();

struct MetricSpec
{
    std::string type;
    MetricFunction function = nullptr;
    PointFilter filter;
};

// The metric sub-dictionary (keywords checked, type from metricTypes()).
MetricSpec readMetricSpec(const Dictionary& metric);

// "rms <v> max <v> n <n> missed <m>"
std::string metricText(const MetricResult& r);
}
