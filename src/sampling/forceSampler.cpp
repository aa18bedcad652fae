#include "forceSampler.H"
#include "caseBodies.H"
#include <limits>

namespace sph
{
ForceSampler::ForceSampler(const std::string& name, const Dictionary& dict) : Sampler(name, "force"), dict_(dict)
{
    dict.checkKeywords(samplerKeywords({"body", "zone"}));
    bodyName_ = dict.getWord("body");
    if (!dict.found("zone")) return;
    const Dictionary& zone = dict.subDict("zone");
    zone.checkKeywords({"min", "max"});
    zone_ = true;
    min_ = zone.getVector("min", &dimLength);
    max_ = zone.getVector("max", &dimLength);
    for (int k = 0; k < 3; ++k)
        if (!(min_[k] <= max_[k]))
            zone.fail("max", "the zone's max " + pointText(max_) + " must be >= its min " + pointText(min_) +
                                 " in every component");
}

std::unique_ptr<Sampler> ForceSampler::create(const std::string& name, const Dictionary& dict)
{
    return std::make_unique<ForceSampler>(name, dict);
}

// fluidForce is not required here: the initial state (blockParticles) has none
std::vector<std::string> ForceSampler::requiredFields() const { return {fieldName::position, fieldName::body}; }
std::vector<std::string> ForceSampler::optionalFields() const { return {fieldName::fluidForce, fieldName::referencePosition}; }

void ForceSampler::start(const SampledState& initial)
{
    initialTime_ = initial.timeName;
    body_ = bodyIndex(initial, dict_, "body");
    const std::string kind = caseBodies(initial)[std::size_t(body_)].kind;
    if (kind != "solid")
        dict_.fail("body", "probe '" + name() + "': body '" + bodyName_ + "' is a " + kind +
                               " body; the force of the water acts on a solid one (fluidForce)");
}

std::vector<std::string> ForceSampler::columns() const
{
    std::vector<std::string> c = componentColumns("fluidForce", 3);
    c.push_back("particles");
    return c;
}

std::vector<std::string> ForceSampler::description() const
{
    std::string what = "body " + bodyName_ + " (index " + std::to_string(body_) + ")";
    if (zone_)
        what += ", particles with referencePosition (else position) in the box " + pointText(min_) + " - " +
                pointText(max_);
    return {what, "fluidForce = sum of the field fluidForce [N]: the force of the water, eq. (24) (NaN in the "
                  "initial state " + initialTime_ + " without it); particles: the particles summed"};
}

bool ForceSampler::inZone(const FieldArray& x, std::size_t i) const
{
    for (int k = 0; k < 3; ++k)
    {
        const double v = valueAsDouble(x, k, i);
        if (!(v >= min_[k] && v <= max_[k])) return false;
    }
    return true;
}

std::vector<double> ForceSampler::sample(const SampledState& s)
{
    const FieldArray* force = s.fields.find(fieldName::fluidForce);
    if (!force && s.timeName != initialTime_)
        throw FatalError("Missing field", "probe '" + name() + "' (type force): state " + s.path +
                                              " has no field '" + fieldName::fluidForce +
                                              "'; the solver writes it only in scenes with water and a solid",
                         SourceLocation{s.path});
    if (force) force = &stateField(s, fieldName::fluidForce, 3);  // its shape checked
    const FieldArray& body = stateField(s, fieldName::body);
    const FieldArray& where = s.fields.has(fieldName::referencePosition)
                                  ? stateField(s, fieldName::referencePosition, 3)
                                  : stateField(s, fieldName::position, 3);
    std::vector<double> row = {0, 0, 0, 0};
    for (std::size_t i = 0; i < body.count(); ++i)
    {
        if (valueAsDouble(body, 0, i) != body_ || (zone_ && !inZone(where, i))) continue;
        for (int k = 0; k < 3; ++k) row[std::size_t(k)] += force ? valueAsDouble(*force, k, i) : 0;
        row[3] += 1;
    }
    if (row[3] == 0)
        throw FatalError("Nothing to sample",
                         "probe '" + name() + "': " +
                             (zone_ ? "the zone " + pointText(min_) + " - " + pointText(max_) + " of " + dict_.describe() +
                                          " selects no particle of body '" + bodyName_ + "' (by " + where.name + ")"
                                    : "body '" + bodyName_ + "' has no particles") +
                             " in state " + s.path,
                         zone_ ? dict_.subDict("zone").where() : SourceLocation{s.path});
    if (!force) row[0] = row[1] = row[2] = std::numeric_limits<double>::quiet_NaN();  // not computed yet
    return row;
}
}
