#include "errorMetric.H"
#include <algorithm>
#include <cmath>
#include <cstdio>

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
}

MetricResult arrivalTimeRms(const Curve& sampled, const Curve& reference, const PointFilter& filter)
{
    const Curve s = withoutNaN(sampled);
    Accumulator acc;
    for (std::size_t p = 0; p < reference.x.size(); ++p)
    {
        const double X = reference.x[p], Y = reference.y[p];
        if (!filter.accepts(X, Y)) continue;
        const auto k = std::size_t(std::find_if(s.y.begin(), s.y.end(), [&](double y) { return y >= Y; }) - s.y.begin());
        if (k == s.y.size()) { ++acc.r.missed; continue; }
        const double xSim = k == 0 ? s.x[0]
                                   : s.x[k - 1] + (Y - s.y[k - 1]) * (s.x[k] - s.x[k - 1]) / (s.y[k] - s.y[k - 1]);
        acc.add(xSim - X);
    }
    return acc.result();
}

MetricResult valueRms(const Curve& sampled, const Curve& reference, const PointFilter& filter)
{
    const Curve s = withoutNaN(sampled);
    Accumulator acc;
    for (std::size_t p = 0; p < reference.x.size(); ++p)
    {
        const double X = reference.x[p], Y = reference.y[p];
        if (!filter.accepts(X, Y)) continue;
        if (s.x.empty() || X < s.x.front() || X > s.x.back()) { ++acc.r.missed; continue; }
        const auto k = std::size_t(std::lower_bound(s.x.begin(), s.x.end(), X) - s.x.begin());
        const double ySim = s.x[k] == X ? s.y[k]
                                        : s.y[k - 1] + (X - s.x[k - 1]) * (s.y[k] - s.y[k - 1]) / (s.x[k] - s.x[k - 1]);
        acc.add(ySim - Y);
    }
    return acc.result();
}

const std::map<std::string, MetricFunction>& metricTypes()
{
    static const std::map<std::string, MetricFunction> types = {
        {"arrivalTimeRms", &arrivalTimeRms},
        {"valueRms", &valueRms},
    };
    return types;
}

MetricSpec readMetricSpec(const Dictionary& d)
{
    d.checkKeywords({"type", "minX", "maxX", "minY", "maxY"});
    std::vector<std::string> names;
    for (const auto& t : metricTypes()) names.push_back(t.first);
    MetricSpec m;
    m.type = d.getChoice("type", names);
    m.function = metricTypes().at(m.type);
    m.filter.minX = d.getScalarOr("minX", m.filter.minX);
    m.filter.maxX = d.getScalarOr("maxX", m.filter.maxX);
    m.filter.minY = d.getScalarOr("minY", m.filter.minY);
    m.filter.maxY = d.getScalarOr("maxY", m.filter.maxY);
    return m;
}

std::string metricText(const MetricResult& r)
{
    char buf[160];
    std::snprintf(buf, sizeof buf, "rms %.6g max %.6g n %zu missed %zu", r.rms, r.max, r.n, r.missed);
    return buf;
}
}
