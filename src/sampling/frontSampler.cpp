#include "frontSampler.H"
#include "caseBodies.H"
#include <cstdint>
#include <cstdio>

namespace sph
{
FrontSampler::FrontSampler(const std::string& name, const Dictionary& dict) : Sampler(name, "front")
{
    dict.checkKeywords(samplerKeywords({"phase", "axis", "side", "minNeighbours", "radius"}));
    phase_ = readPhase(dict, "phase", ParticleKind::fluid);
    const std::string axis = dict.getChoiceOr("axis", {"x", "y", "z"}, "x");
    rule_.axis = axis[0] - 'x';
    rule_.maximum = dict.getChoiceOr("side", {"max", "min"}, "max") == "max";
    const long minN = dict.getIntOr("minNeighbours", 4);
    if (minN < 0) dict.fail("minNeighbours", "minNeighbours must be >= 0, got " + std::to_string(minN));
    rule_.minNeighbours = int(minN);
    radiusGiven_ = dict.found("radius");
    if (radiusGiven_) rule_.radius = dict.getPositive("radius", &dimLength);
}

std::unique_ptr<Sampler> FrontSampler::create(const std::string& name, const Dictionary& dict)
{
    return std::make_unique<FrontSampler>(name, dict);
}

std::vector<std::string> FrontSampler::requiredFields() const { return {fieldName::position, fieldName::kind}; }

void FrontSampler::start(const SampledState& initial)
{
    if (!radiusGiven_) rule_.radius = 2 * numericAttribute(initial, "dp");
}

std::vector<std::string> FrontSampler::columns() const { return {std::string(1, char('x' + rule_.axis)), "beyond"}; }

std::vector<std::string> FrontSampler::description() const
{
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "front of phase %s: the %s %c of a particle with >= %d other %s particles within %g m",
                  particleKindName(phase_), rule_.maximum ? "largest" : "smallest", char('x' + rule_.axis),
                  rule_.minNeighbours, particleKindName(phase_), rule_.radius);
    return {buf, "beyond: particles of the phase beyond the front (ignored as detached)"};
}

std::vector<double> FrontSampler::sample(const SampledState& s)
{
    const FieldArray& pos = stateField(s, fieldName::position);
    const FieldArray& kind = stateField(s, fieldName::kind);
    std::vector<double> x, y, z;
    for (std::size_t i = 0; i < pos.count(); ++i)
        if (valueAsDouble(kind, 0, i) == double(std::int8_t(phase_)))
        {
            x.push_back(valueAsDouble(pos, 0, i));
            y.push_back(valueAsDouble(pos, 1, i));
            z.push_back(valueAsDouble(pos, 2, i));
        }
    const FrontResult r = frontPosition(x, y, z, rule_);
    return {r.position, double(r.beyond)};
}
}
