#include "stateFieldAccess.H"
#include "caseIO/timeDirectories.H"
#include "sphCore/fatalError.H"
#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace sph
{
SampledState readSampledState(const std::string& caseDir, double time, const std::string& timeName,
                              const std::vector<std::string>& required)
{
    SampledState s;
    s.time = time;
    s.timeName = timeName;
    s.path = stateFilePath(caseDir, timeName);
    s.caseDir = caseDir;
    s.fields = readState(s.path, &s.meta, required);
    return s;
}

const FieldArray& stateField(const SampledState& s, const std::string& name)
{
    if (const FieldArray* f = s.fields.find(name)) return *f;
    std::string have;
    for (const FieldArray& f : s.fields.fields()) have += " " + f.name;
    throw FatalError("Missing field", "state " + s.path + " has no field '" + name + "'; it has:" + have,
                     SourceLocation{s.path});
}

const FieldArray& stateField(const SampledState& s, const std::string& name, int components)
{
    const FieldArray& a = stateField(s, name);
    if (a.components != components)
        throw FatalError("Field changed shape", "field '" + a.name + "' of state " + s.path + " has " +
                                                    std::to_string(a.components) + " components, the initial state " +
                                                    std::to_string(components),
                         SourceLocation{s.path});
    return a;
}

double valueAsDouble(const FieldArray& f, int k, std::size_t i)
{
    const std::size_t at = std::size_t(k) * f.count() + i;
    switch (f.type)
    {
        case FieldType::int8: return f.data<std::int8_t>()[at];
        case FieldType::int32: return f.data<std::int32_t>()[at];
        case FieldType::int64: return double(f.data<std::int64_t>()[at]);
        case FieldType::float32: return f.data<float>()[at];
        case FieldType::float64: return f.data<double>()[at];
    }
    return 0;
}

std::vector<double> componentAsDouble(const FieldArray& f, int k)
{
    std::vector<double> v(f.count());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = valueAsDouble(f, k, i);
    return v;
}

double numericAttribute(const SampledState& s, const std::string& name)
{
    const auto it = s.meta.attributes.find(name);
    if (it == s.meta.attributes.end())
        throw FatalError("Missing state attribute", "state " + s.path + " has no attribute '" + name +
                                                        "' (blockParticles writes it); give it in the dictionary",
                         SourceLocation{s.path});
    char* end = nullptr;
    const double v = std::strtod(it->second.c_str(), &end);
    if (it->second.empty() || *end != '\0' || !std::isfinite(v))
        throw FatalError("Bad state attribute", "attribute '" + name + "' of state " + s.path + " is '" +
                                                    it->second + "', expected a number",
                         SourceLocation{s.path});
    return v;
}
}
