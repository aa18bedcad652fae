#include "errorMetric.H"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace sph
{
namespace
{
Curve withoutNaN(const Curve& c)
{
    Curve out;
    for (std::size_t k = 0; k < c.x.size(); ++k)
        if (std::isfinite(c.x[k]) && std::isfinite(c.y[k]))
        {
            out.x.push_back(c.x[k]);
            out.y.push_back(c.y[k]);
        }
    return out;
}

struct Accumulator
{
    MetricResult r;
    double sum2 = 0;
    void add(double d)
    {
        sum2 += d * d;
        r.max = r.n == 0 ? std::fabs(d) : std::max(r.max, std::fabs(d));
        ++r.n;
    }
    MetricResult result()
    {
        if (r.n) r.rms = std::sqrt(sum2 / double(r.n));
        return r;
    }
};

// (time, y) of the sample of largest |d| in [a, b), refined by the parabola
// through it and its neighbours (kept when the vertex falls outside them)
std::pair<double, double> halfPeriodPeak(const Curve& c, const std::vector<double>& d, std::size_t a, std::size_t b)
{
    std::size_t k = a;
    for (std::size_t j = a; j < b; ++j)
        if (std::fabs(d[j]) > std::fabs(d[k])) k = j;
    if (k == 0 || k + 1 >= d.size()) return {c.x[k], c.y[k]};
    const double h0 = c.x[k - 1] - c.x[k], h2 = c.x[k + 1] - c.x[k];
    const double s0 = (c.y[k - 1] - c.y[k]) / h0, s2 = (c.y[k + 1] - c.y[k]) / h2;
    const double curvature = (s2 - s0) / (h2 - h0), slope = s2 - curvature * h2;
    if (curvature == 0) return {c.x[k], c.y[k]};
    const double t = -slope / (2 * curvature);
    if (!(t >= h0 && t <= h2)) return {c.x[k], c.y[k]};
    return {c.x[k] + t, c.y[k] - slope * slope / (4 * curvature)};
}

std::string formatted(const char* fmt, double a, double b = 0)
{
    char buf[96];
    std::snprintf(buf, sizeof buf, fmt, a, b);
    return buf;
}
}

namespace
{
// rms and max of difference(s, X, Y) over the reference points the filter
// accepts, s the sampled curve without NaN; a nullopt difference is "missed"
template <class Difference>
MetricResult againstReference(const Curve& sampled, const Curve& reference, const PointFilter& filter,
                              Difference difference)
{
    const Curve s = withoutNaN(sampled);
    Accumulator acc;
    for (std::size_t p = 0; p < reference.x.size(); ++p)
    {
        const double X = reference.x[p], Y = reference.y[p];
        if (!filter.accepts(X, Y)) continue;
        if (const std::optional<double> d = difference(s, X, Y)) acc.add(*d);
        else ++acc.r.missed;
    }
    return acc.result();
}
}

MetricResult arrivalTimeRms(const Curve& sampled, const Curve& reference, const PointFilter& filter)
{
    return againstReference(sampled, reference, filter, [](const Curve& s, double X, double Y) -> std::optional<double> {
        const auto k = std::size_t(std::find_if(s.y.begin(), s.y.end(), [&](double y) { return y >= Y; }) - s.y.begin());
        if (k == s.y.size()) return std::nullopt;
        const double xSim = k == 0 ? s.x[0]
                                   : s.x[k - 1] + (Y - s.y[k - 1]) * (s.x[k] - s.x[k - 1]) / (s.y[k] - s.y[k - 1]);
        return xSim - X;
    });
}

MetricResult valueRms(const Curve& sampled, const Curve& reference, const PointFilter& filter)
{
    return againstReference(sampled, reference, filter, [](const Curve& s, double X, double Y) -> std::optional<double> {
        if (s.x.empty() || X < s.x.front() || X > s.x.back()) return std::nullopt;
        const auto k = std::size_t(std::lower_bound(s.x.begin(), s.x.end(), X) - s.x.begin());
        const double ySim = s.x[k] == X ? s.y[k]
                                        : s.y[k - 1] + (X - s.x[k - 1]) * (s.y[k] - s.y[k - 1]) / (s.x[k] - s.x[k - 1]);
        return ySim - Y;
    });
}

namespace
{
// the sample of largest y among those the filter accepts: (x, y), or NaNs
std::pair<double, double> largestSample(const Curve& c, const PointFilter& filter, std::size_t& used)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::pair<double, double> best{nan, nan};
    used = 0;
    for (std::size_t k = 0; k < c.x.size(); ++k)
    {
        if (!std::isfinite(c.x[k]) || !std::isfinite(c.y[k]) || !filter.accepts(c.x[k], c.y[k])) continue;
        if (used++ == 0 || c.y[k] > best.second) best = {c.x[k], c.y[k]};
    }
    return best;
}
}

MetricResult peakValue(const Curve& sampled, const Curve& reference, const PointFilter& filter)
{
    std::size_t used = 0, referenceUsed = 0;
    const auto [x, y] = largestSample(sampled, filter, used);
    const auto [X, Y] = largestSample(reference, filter, referenceUsed);
    MetricResult r;
    r.n = used;
    r.values = {{"peak", y},      {"time", x},
                {"reference", Y}, {"referenceTime", X},
                {"relativeError", (y - Y) / Y}, {"timeError", x - X}};
    return r;
}

double OscillationAnalysis::amplitude(std::size_t k) const
{
    if (k == 0 || k >= peaks.size()) return std::numeric_limits<double>::quiet_NaN();
    return 0.5 * std::fabs(peaks[k].second - peaks[k - 1].second);
}

OscillationAnalysis analyseOscillation(const Curve& sampled)
{
    const Curve c = withoutNaN(sampled);
    OscillationAnalysis a;
    const std::size_t n = c.x.size();
    if (n < 2 || !(c.x.back() > c.x.front())) return a;
    double area = 0;
    for (std::size_t k = 1; k < n; ++k) area += 0.5 * (c.y[k] + c.y[k - 1]) * (c.x[k] - c.x[k - 1]);
    a.mean = area / (c.x.back() - c.x.front());
    std::vector<double> d(n);
    for (std::size_t k = 0; k < n; ++k) d[k] = c.y[k] - a.mean;

    std::size_t halfStart = n;  // first sample after the last crossing (n: none yet)
    for (std::size_t k = 1; k < n; ++k)
    {
        const bool up = d[k - 1] < 0 && d[k] >= 0, down = d[k - 1] >= 0 && d[k] < 0;
        if (!up && !down) continue;
        const double t = c.x[k - 1] - d[k - 1] * (c.x[k] - c.x[k - 1]) / (d[k] - d[k - 1]);
        (up ? a.upward : a.downward).push_back(t);
        if (halfStart < n) a.peaks.push_back(halfPeriodPeak(c, d, halfStart, k));
        halfStart = k;
    }
    double sum = 0;
    for (const std::vector<double>* t : {&a.upward, &a.downward})
        if (t->size() >= 2)
        {
            sum += t->back() - t->front();
            a.spacings += t->size() - 1;
        }
    if (a.spacings) a.period = sum / double(a.spacings);
    return a;
}

MetricResult oscillationPeriod(const Curve& sampled, double referencePeriod, const PointFilter& filter)
{
    Curve used;
    for (std::size_t k = 0; k < sampled.x.size(); ++k)
        if (filter.accepts(sampled.x[k], sampled.y[k]))
        {
            used.x.push_back(sampled.x[k]);
            used.y.push_back(sampled.y[k]);
        }
    const OscillationAnalysis a = analyseOscillation(used);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double first = a.amplitude(1), last = a.peaks.size() > 1 ? a.amplitude(a.peaks.size() - 1) : nan;
    MetricResult r;
    r.n = a.spacings;
    r.values = {{"period", a.period},
                {"reference", referencePeriod},
                {"relativeError", (a.period - referencePeriod) / referencePeriod},
                {"halfPeriods", double(a.peaks.size())},
                {"firstAmplitude", first},
                {"lastAmplitude", last},
                {"amplitudeRatio", last / first}};
    r.details.push_back(formatted("# mean %.9g; the peak of each half period between zero crossings of y - mean,", a.mean));
    r.details.push_back("# amplitude = |peak - previous peak| / 2");
    r.details.push_back("# time peak amplitude");
    for (std::size_t k = 0; k < a.peaks.size(); ++k)
        r.details.push_back(formatted("%.9g %.9g", a.peaks[k].first, a.peaks[k].second) +
                            formatted(" %.9g", a.amplitude(k)));
    return r;
}

const std::map<std::string, MetricFunction>& metricTypes()
{
    static const std::map<std::string, MetricFunction> types = {
        {"arrivalTimeRms", &arrivalTimeRms},
        {"valueRms", &valueRms},
        {"peak", &peakValue},
    };
    return types;
}

const std::map<std::string, ScalarMetricType>& scalarMetricTypes()
{
    static const std::map<std::string, ScalarMetricType> types = {
        {"oscillationPeriod", {&oscillationPeriod, "period"}},
    };
    return types;
}

MetricSpec readMetricSpec(const Dictionary& d)
{
    std::vector<std::string> names;
    for (const auto& t : metricTypes()) names.push_back(t.first);
    for (const auto& t : scalarMetricTypes()) names.push_back(t.first);
    std::sort(names.begin(), names.end());
    MetricSpec m;
    m.type = d.getChoice("type", names);
    const auto scalar = scalarMetricTypes().find(m.type);
    if (scalar == scalarMetricTypes().end())
    {
        d.checkKeywords({"type", "minX", "maxX", "minY", "maxY"});
        m.function = metricTypes().at(m.type);
    }
    else
    {
        m.scalarFunction = scalar->second.function;
        m.referenceKeyword = scalar->second.referenceKeyword;
        d.checkKeywords({"type", m.referenceKeyword, "column", "minX", "maxX", "minY", "maxY"});
        m.referenceValue = d.getPositive(m.referenceKeyword);
        m.column = d.getWordOr("column", "");
    }
    m.filter.minX = d.getScalarOr("minX", m.filter.minX);
    m.filter.maxX = d.getScalarOr("maxX", m.filter.maxX);
    m.filter.minY = d.getScalarOr("minY", m.filter.minY);
    m.filter.maxY = d.getScalarOr("maxY", m.filter.maxY);
    return m;
}

std::string metricText(const MetricResult& r)
{
    if (!r.values.empty())
    {
        std::string text;
        for (const auto& v : r.values) text += v.first + " " + formatted("%.6g", v.second) + " ";
        return text + "n " + std::to_string(r.n);
    }
    char buf[160];
    std::snprintf(buf, sizeof buf, "rms %.6g max %.6g n %zu missed %zu", r.rms, r.max, r.n, r.missed);
    return buf;
}

std::string metricFileText(const MetricResult& r)
{
    std::string text = metricText(r) + "\n";
    for (const std::string& line : r.details) text += line + "\n";
    return text;
}
}
