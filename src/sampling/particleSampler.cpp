#include "particleSampler.H"
#include "caseBodies.H"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace sph
{
namespace
{
const std::vector<std::string> baseFields = {"position", "displacement", "velocity", "pressure", "density"};

struct BodyBox
{
    std::array<double, 3> min{}, max{};
    bool empty = true;
    bool contains(const std::array<double, 3>& p, double grow) const
    {
        if (empty) return false;
        for (int k = 0; k < 3; ++k)
            if (p[k] < min[k] - grow || p[k] > max[k] + grow) return false;
        return true;
    }
};

std::vector<BodyBox> bodyBoxes(const FieldArray& pos, const FieldArray& body, std::size_t bodies)
{
    std::vector<BodyBox> boxes(bodies);
    for (std::size_t i = 0; i < pos.count(); ++i)
    {
        const double b = valueAsDouble(body, 0, i);
        if (b < 0 || b >= double(bodies)) continue;
        BodyBox& box = boxes[std::size_t(b)];
        for (int k = 0; k < 3; ++k)
        {
            const double v = valueAsDouble(pos, k, i);
            box.min[k] = box.empty ? v : std::min(box.min[k], v);
            box.max[k] = box.empty ? v : std::max(box.max[k], v);
        }
        box.empty = false;
    }
    return boxes;
}
}

ParticleSampler::ParticleSampler(const std::string& name, const Dictionary& dict)
    : Sampler(name, "particle"), dict_(dict)
{
    dict.checkKeywords(samplerKeywords({"body", "position", "fields"}));
    requested_ = dict.getVector("position", &dimLength);
    if (dict.found("fields"))
        for (const std::string& f : dict.getWordList("fields"))
            if (std::find(baseFields.begin(), baseFields.end(), f) == baseFields.end() &&
                std::find(extraFields_.begin(), extraFields_.end(), f) == extraFields_.end())
                extraFields_.push_back(f);
    if (dict.found("body")) bodyName_ = dict.getWord("body");
}

std::unique_ptr<Sampler> ParticleSampler::create(const std::string& name, const Dictionary& dict)
{
    return std::make_unique<ParticleSampler>(name, dict);
}

std::vector<std::string> ParticleSampler::requiredFields() const
{
    std::vector<std::string> r = {fieldName::position, fieldName::velocity, fieldName::pressure,
                                  fieldName::density, fieldName::id, fieldName::body};
    r.insert(r.end(), extraFields_.begin(), extraFields_.end());
    return r;
}

void ParticleSampler::start(const SampledState& s)
{
    const FieldArray& pos = stateField(s, fieldName::position);
    const FieldArray& body = stateField(s, fieldName::body);
    const FieldArray& id = stateField(s, fieldName::id);
    const std::vector<CaseBody> bodies = caseBodies(s);
    const double grow = s.meta.attributes.count("dp") ? numericAttribute(s, "dp") : 0.0;
    const std::vector<BodyBox> boxes = bodyBoxes(pos, body, bodies.size());

    std::vector<char> candidate(bodies.size(), 0);
    if (!bodyName_.empty()) candidate[std::size_t(bodyIndex(s, dict_, "body"))] = 1;
    else
        for (std::size_t b = 0; b < bodies.size(); ++b) candidate[b] = boxes[b].contains(requested_, grow);
    bool inside = false;
    for (std::size_t b = 0; b < bodies.size(); ++b) inside = inside || (candidate[b] && boxes[b].contains(requested_, grow));
    if (!inside)
    {
        std::string list;
        for (std::size_t b = 0; b < bodies.size(); ++b)
            if (bodyName_.empty() || bodies[b].name == bodyName_)
                list += "\n    " + bodies[b].name + ": " +
                        (boxes[b].empty ? std::string("no particles")
                                        : pointText(boxes[b].min) + " - " + pointText(boxes[b].max));
        dict_.fail("position", "probe '" + name() + "' at " + pointText(requested_) + " is outside " +
                                   (bodyName_.empty() ? std::string("every body") : "body '" + bodyName_ + "'") +
                                   " of the initial state " + s.path + " (bounding boxes grown by dp = " +
                                   std::to_string(grow) + "):" + list);
    }
    double best = std::numeric_limits<double>::infinity();
    std::size_t bestIndex = 0;
    for (std::size_t i = 0; i < pos.count(); ++i)
    {
        const double b = valueAsDouble(body, 0, i);
        if (b < 0 || b >= double(bodies.size()) || !candidate[std::size_t(b)]) continue;
        double d2 = 0;
        for (int k = 0; k < 3; ++k) d2 += std::pow(valueAsDouble(pos, k, i) - requested_[k], 2);
        if (d2 < best) { best = d2; bestIndex = i; }
    }
    id_ = id.data<std::int64_t>()[bestIndex];
    for (int k = 0; k < 3; ++k) initial_[k] = valueAsDouble(pos, k, bestIndex);
    distance_ = std::sqrt(best);
    initialTime_ = s.time;
    bodyName_ = bodies[std::size_t(valueAsDouble(body, 0, bestIndex))].name;
    extraComponents_.clear();
    for (const std::string& f : extraFields_) extraComponents_.push_back(stateField(s, f).components);
}

std::vector<std::string> ParticleSampler::columns() const
{
    std::vector<std::string> c;
    for (const char* f : {"position", "displacement", "velocity"})
        for (const std::string& n : componentColumns(f, 3)) c.push_back(n);
    c.push_back("pressure");
    c.push_back("density");
    for (std::size_t f = 0; f < extraFields_.size(); ++f)
        for (const std::string& n : componentColumns(extraFields_[f], extraComponents_[f])) c.push_back(n);
    return c;
}

std::vector<std::string> ParticleSampler::description() const
{
    char buf[320];
    std::snprintf(buf, sizeof buf, "particle id %lld of body %s, nearest to %s (distance %g m) at time %g, initial position %s",
                  (long long)id_, bodyName_.c_str(), pointText(requested_).c_str(), distance_, initialTime_,
                  pointText(initial_).c_str());
    return {buf, "displacement = position - initial position"};
}

std::vector<double> ParticleSampler::sample(const SampledState& s)
{
    const FieldArray& idField = stateField(s, fieldName::id);
    const std::int64_t* ids = idField.data<std::int64_t>();
    const std::size_t n = idField.count();
    const std::size_t i = std::size_t(std::find(ids, ids + n, id_) - ids);
    if (i == n)
        throw FatalError("Particle lost", "probe '" + name() + "': particle id " + std::to_string(id_) +
                                              " is not in state " + s.path,
                         SourceLocation{s.path});
    const FieldArray& pos = stateField(s, fieldName::position);
    const FieldArray& vel = stateField(s, fieldName::velocity);
    std::vector<double> row;
    for (int k = 0; k < 3; ++k) row.push_back(valueAsDouble(pos, k, i));
    for (int k = 0; k < 3; ++k) row.push_back(valueAsDouble(pos, k, i) - initial_[k]);
    for (int k = 0; k < 3; ++k) row.push_back(valueAsDouble(vel, k, i));
    row.push_back(valueAsDouble(stateField(s, fieldName::pressure), 0, i));
    row.push_back(valueAsDouble(stateField(s, fieldName::density), 0, i));
    for (std::size_t f = 0; f < extraFields_.size(); ++f)
    {
        const FieldArray& a = stateField(s, extraFields_[f], extraComponents_[f]);
        for (int k = 0; k < a.components; ++k) row.push_back(valueAsDouble(a, k, i));
    }
    return row;
}
}
