#include "pointSampler.H"
#include "caseBodies.H"
#include "shepardInterpolation.H"
#include <cstdint>
#include <cstdio>

namespace sph
{
PointSampler::PointSampler(const std::string& name, const Dictionary& dict) : Sampler(name, "point")
{
    dict.checkKeywords(samplerKeywords({"position", "phase", "fields", "h"}));
    position_ = dict.getVector("position", &dimLength);
    phase_ = readPhase(dict, "phase", ParticleKind::fluid);
    fields_ = dict.found("fields") ? dict.getWordList("fields")
                                   : std::vector<std::string>{fieldName::pressure, fieldName::velocity, fieldName::density};
    if (fields_.empty()) dict.fail("fields", "the list of fields to interpolate is empty");
    hGiven_ = dict.found("h");
    if (hGiven_) h_ = dict.getPositive("h", &dimLength);
}

std::unique_ptr<Sampler> PointSampler::create(const std::string& name, const Dictionary& dict)
{
    return std::make_unique<PointSampler>(name, dict);
}

std::vector<std::string> PointSampler::requiredFields() const
{
    std::vector<std::string> r = {fieldName::position, fieldName::kind, fieldName::mass, fieldName::density};
    r.insert(r.end(), fields_.begin(), fields_.end());
    return r;
}

void PointSampler::start(const SampledState& initial)
{
    if (!hGiven_) h_ = numericAttribute(initial, "h");
    components_.clear();
    for (const std::string& f : fields_) components_.push_back(stateField(initial, f).components);
}

std::vector<std::string> PointSampler::columns() const
{
    std::vector<std::string> c;
    for (std::size_t f = 0; f < fields_.size(); ++f)
        for (const std::string& n : componentColumns(fields_[f], components_[f])) c.push_back(n);
    c.push_back("inRange");
    c.push_back("neighbours");
    return c;
}

std::vector<std::string> PointSampler::description() const
{
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "point %s: Shepard-normalised Wendland C2 interpolation from the %s particles, h = %g m (support %g m)",
                  pointText(position_).c_str(), particleKindName(phase_), h_, 2 * h_);
    return {buf, "inRange 0: no particle of the phase within the support, values NaN"};
}

std::vector<double> PointSampler::sample(const SampledState& s)
{
    const FieldArray& pos = stateField(s, fieldName::position);
    const FieldArray& kind = stateField(s, fieldName::kind);
    const FieldArray& mass = stateField(s, fieldName::mass);
    const FieldArray& rho = stateField(s, fieldName::density);
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < pos.count(); ++i)
        if (valueAsDouble(kind, 0, i) == double(std::int8_t(phase_))) members.push_back(i);
    std::vector<double> x, y, z, volume;
    for (std::size_t i : members)
    {
        x.push_back(valueAsDouble(pos, 0, i));
        y.push_back(valueAsDouble(pos, 1, i));
        z.push_back(valueAsDouble(pos, 2, i));
        volume.push_back(valueAsDouble(mass, 0, i) / valueAsDouble(rho, 0, i));
    }
    std::vector<std::vector<double>> values;
    for (std::size_t f = 0; f < fields_.size(); ++f)
    {
        const FieldArray& a = stateField(s, fields_[f], components_[f]);
        for (int k = 0; k < a.components; ++k)
        {
            std::vector<double> v;
            for (std::size_t i : members) v.push_back(valueAsDouble(a, k, i));
            values.push_back(std::move(v));
        }
    }
    std::vector<const std::vector<double>*> ptrs;
    for (const auto& v : values) ptrs.push_back(&v);
    const ShepardSample r = shepardInterpolate(position_, x, y, z, volume, ptrs, h_);
    std::vector<double> row = r.values;
    row.push_back(r.neighbours > 0 ? 1.0 : 0.0);
    row.push_back(double(r.neighbours));
    return row;
}
}
