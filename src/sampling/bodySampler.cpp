#include "bodySampler.H"
#include "caseBodies.H"
#include <algorithm>

namespace sph
{
BodySampler::BodySampler(const std::string& name, const Dictionary& dict) : Sampler(name, "body"), dict_(dict)
{
    dict.checkKeywords(samplerKeywords({"body"}));
    bodyName_ = dict.getWord("body");
}

std::unique_ptr<Sampler> BodySampler::create(const std::string& name, const Dictionary& dict)
{
    return std::make_unique<BodySampler>(name, dict);
}

std::vector<std::string> BodySampler::requiredFields() const
{
    return {fieldName::position, fieldName::velocity, fieldName::mass, fieldName::body};
}

void BodySampler::start(const SampledState& initial) { body_ = bodyIndex(initial, dict_, "body"); }

std::vector<std::string> BodySampler::columns() const
{
    std::vector<std::string> c;
    for (const char* f : {"centreOfMass", "min", "max"})
        for (const std::string& n : componentColumns(f, 3)) c.push_back(n);
    c.push_back("kineticEnergy");
    c.push_back("mass");
    return c;
}

std::vector<std::string> BodySampler::description() const
{
    return {"body " + bodyName_ + " (index " + std::to_string(body_) +
            "): mass-weighted centre, bounding box, kinetic energy 0.5 sum m |v|^2 [J], mass [kg]"};
}

std::vector<double> BodySampler::sample(const SampledState& s)
{
    const FieldArray& pos = stateField(s, fieldName::position);
    const FieldArray& vel = stateField(s, fieldName::velocity);
    const FieldArray& mass = stateField(s, fieldName::mass);
    const FieldArray& body = stateField(s, fieldName::body);
    double m = 0, ke = 0, c[3] = {0, 0, 0}, lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    std::size_t n = 0;
    for (std::size_t i = 0; i < pos.count(); ++i)
    {
        if (valueAsDouble(body, 0, i) != body_) continue;
        const double mi = valueAsDouble(mass, 0, i);
        double v2 = 0;
        for (int k = 0; k < 3; ++k)
        {
            const double x = valueAsDouble(pos, k, i), v = valueAsDouble(vel, k, i);
            c[k] += mi * x;
            v2 += v * v;
            lo[k] = n ? std::min(lo[k], x) : x;
            hi[k] = n ? std::max(hi[k], x) : x;
        }
        m += mi;
        ke += 0.5 * mi * v2;
        ++n;
    }
    if (n == 0 || !(m > 0))
        throw FatalError("Empty body", "probe '" + name() + "': body '" + bodyName_ + "' has no particles of positive mass in state " + s.path,
                         SourceLocation{s.path});
    return {c[0] / m, c[1] / m, c[2] / m, lo[0], lo[1], lo[2], hi[0], hi[1], hi[2], ke, m};
}
}
