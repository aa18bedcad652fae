#include "heightSampler.H"
#include "caseBodies.H"
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numeric>

namespace sph
{
namespace
{
// the two axes across `axis`, in x, y, z order
std::array<int, 2> acrossAxes(int axis) { return {axis == 0 ? 1 : 0, axis == 2 ? 1 : 2}; }
}

HeightSampler::HeightSampler(const std::string& name, const Dictionary& dict) : Sampler(name, "height")
{
    dict.checkKeywords(samplerKeywords({"position", "axis", "phase", "radius", "minNeighbours"}));
    axis_ = dict.getChoiceOr("axis", {"x", "y", "z"}, "z")[0] - 'x';
    const std::vector<double> p = dict.getScalarList("position");
    const std::array<int, 2> across = acrossAxes(axis_);
    if (p.size() == 2) line_ = {p[0], p[1]};
    else if (p.size() == 3) line_ = {p[across[0]], p[across[1]]};
    else
        dict.fail("position", "position must be the line's 2 coordinates across the axis, e.g. (x y) for axis z, or a "
                              "point (x y z) on it; got " + std::to_string(p.size()) + " numbers");
    phase_ = readPhase(dict, "phase", ParticleKind::fluid);
    const long minN = dict.getIntOr("minNeighbours", 4);
    if (minN < 0) dict.fail("minNeighbours", "minNeighbours must be >= 0, got " + std::to_string(minN));
    minNeighbours_ = int(minN);
    radiusGiven_ = dict.found("radius");
    if (radiusGiven_) radius_ = dict.getPositive("radius", &dimLength);
}

std::unique_ptr<Sampler> HeightSampler::create(const std::string& name, const Dictionary& dict)
{
    return std::make_unique<HeightSampler>(name, dict);
}

std::vector<std::string> HeightSampler::requiredFields() const { return {fieldName::position, fieldName::kind}; }

void HeightSampler::start(const SampledState& initial)
{
    dp_ = numericAttribute(initial, "dp");
    if (!radiusGiven_) radius_ = 2 * dp_;
}

std::vector<std::string> HeightSampler::columns() const { return {"height", "wet", "above"}; }

std::vector<std::string> HeightSampler::description() const
{
    const std::array<int, 2> across = acrossAxes(axis_);
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "height along %c of phase %s on the line %c = %g, %c = %g: the %c of the highest %s particle within "
                  "%g m of the line with >= %d other %s particles within %g m, + dp/2 (dp %g m)",
                  char('x' + axis_), particleKindName(phase_), char('x' + across[0]), line_[0], char('x' + across[1]),
                  line_[1], char('x' + axis_), particleKindName(phase_), radius_, minNeighbours_,
                  particleKindName(phase_), radius_, dp_);
    return {buf, "wet 0: no particle qualifies (none near the line), height NaN",
            "above: particles near the line above the top one (ignored as detached)"};
}

std::vector<double> HeightSampler::sample(const SampledState& s)
{
    const FieldArray& pos = stateField(s, fieldName::position);
    const FieldArray& kind = stateField(s, fieldName::kind);
    const std::array<int, 2> across = acrossAxes(axis_);
    // the phase within 2 radius of the line: every neighbour of a column particle is among them
    std::vector<std::array<double, 3>> near;
    std::vector<std::size_t> column;  // indices into near
    for (std::size_t i = 0; i < pos.count(); ++i)
    {
        if (valueAsDouble(kind, 0, i) != double(std::int8_t(phase_))) continue;
        const std::array<double, 3> x{valueAsDouble(pos, 0, i), valueAsDouble(pos, 1, i), valueAsDouble(pos, 2, i)};
        const double da = x[across[0]] - line_[0], db = x[across[1]] - line_[1];
        const double d2 = da * da + db * db;
        if (d2 > 4 * radius_ * radius_) continue;
        if (d2 < radius_ * radius_) column.push_back(near.size());
        near.push_back(x);
    }
    std::sort(column.begin(), column.end(),
              [&](std::size_t a, std::size_t b) { return near[a][axis_] > near[b][axis_]; });
    const auto qualifies = [&](std::size_t i) {
        int count = 0;
        for (std::size_t j = 0; j < near.size() && count < minNeighbours_; ++j)
        {
            const double dx = near[j][0] - near[i][0], dy = near[j][1] - near[i][1], dz = near[j][2] - near[i][2];
            if (j != i && dx * dx + dy * dy + dz * dz <= radius_ * radius_) ++count;
        }
        return count >= minNeighbours_;
    };
    for (std::size_t k = 0; k < column.size(); ++k)
    {
        if (!qualifies(column[k])) continue;
        const double top = near[column[k]][axis_];
        const auto above = std::count_if(column.begin(), column.begin() + long(k),
                                         [&](std::size_t m) { return near[m][axis_] != top; });
        return {top + dp_ / 2, 1.0, double(above)};
    }
    return {std::numeric_limits<double>::quiet_NaN(), 0.0, double(column.size())};
}
}
