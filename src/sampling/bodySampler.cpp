#include "bodySampler.H"
#include "caseBodies.H"
#include "solid/solidEnergy.H"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

namespace sph
{
namespace
{
constexpr const char* deviatoricStressField = "deviatoricStress";  // written by the solid solver

std::string number(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}
}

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

// the solid's strain energy, when the state has its stresses
std::vector<std::string> BodySampler::optionalFields() const
{
    return {fieldName::material, deviatoricStressField, fieldName::density, fieldName::pressure};
}

void BodySampler::start(const SampledState& initial)
{
    body_ = bodyIndex(initial, dict_, "body");
    solid_ = caseBodies(initial)[std::size_t(body_)].kind == "solid" && initial.fields.has(fieldName::material);
    if (solid_) readModuli(initial);
}

void BodySampler::readModuli(const SampledState& initial)
{
    // the material of the body's particles
    const FieldArray& material = stateField(initial, fieldName::material);
    const FieldArray& body = stateField(initial, fieldName::body);
    int m = -1;
    for (std::size_t i = 0; i < body.count(); ++i)
    {
        if (valueAsDouble(body, 0, i) != body_) continue;
        const int mi = int(valueAsDouble(material, 0, i));
        if (m >= 0 && mi != m)
            throw FatalError("Mixed materials", "probe '" + name() + "': solid body '" + bodyName_ + "' has particles of materials " +
                                                    std::to_string(m) + " and " + std::to_string(mi) + " in " + initial.path +
                                                    "; its strain energy needs one material",
                             SourceLocation{initial.path});
        m = mi;
    }
    const auto names = initial.meta.attributes.find("materials");
    std::vector<std::string> materials;
    if (names != initial.meta.attributes.end())
    {
        std::istringstream is(names->second);
        for (std::string w; is >> w;) materials.push_back(w);
    }
    if (m < 0 || std::size_t(m) >= materials.size())
        throw FatalError("Missing material table", "state " + initial.path + " names no material " + std::to_string(m) +
                                                       " of body '" + bodyName_ + "' in its 'materials' attribute "
                                                       "(written by blockParticles)",
                         SourceLocation{initial.path});
    material_ = materials[std::size_t(m)];

    const std::string props = (std::filesystem::path(initial.caseDir) / "constant" / "physicalProperties").string();
    const Dictionary top = Dictionary::readFile(props);
    const Dictionary& mats = top.subDict("materials");
    if (!mats.isDict(material_))
        mats.fail(material_, "probe '" + name() + "' needs the material '" + material_ + "' of solid body '" +
                                 bodyName_ + "' { type solid; rho ..; E ..; nu ..; } for its strain energy");
    const Dictionary& d = mats.subDict(material_);
    if (d.getChoice("type", {"fluid", "solid"}) != "solid")
        d.fail("type", "material '" + material_ + "' of solid body '" + bodyName_ + "' must be of type solid");
    const double E = d.getPositive("E", &dimPressure);
    const double nu = d.getScalar("nu", &dimless);
    if (!(nu > -1 && nu < 0.5)) d.fail("nu", "'nu' (Poisson ratio) must be in (-1, 0.5)");
    K_ = E / (3 * (1 - 2 * nu));
    mu_ = E / (2 * (1 + nu));
}

std::vector<std::string> BodySampler::columns() const
{
    std::vector<std::string> c;
    for (const char* f : {"centreOfMass", "min", "max"})
        for (const std::string& n : componentColumns(f, 3)) c.push_back(n);
    c.push_back("kineticEnergy");
    c.push_back("mass");
    if (solid_)
    {
        for (const char* n : {"strainEnergy", "totalEnergy", "deviatoricEnergy", "volumetricEnergy"}) c.push_back(n);
    }
    return c;
}

std::vector<std::string> BodySampler::description() const
{
    std::vector<std::string> d = {"body " + bodyName_ + " (index " + std::to_string(body_) +
                                  "): mass-weighted centre, bounding box, kinetic energy 0.5 sum m |v|^2 [J], mass [kg]"};
    if (solid_)
    {
        d.push_back("strainEnergy = sum m/rho [S:S/(4 mu) + p^2/(2 K)] [J] of material " + material_ + ": K = " +
                    number(K_) + " Pa, mu = " + number(mu_) + " Pa; NaN where the state has no " + deviatoricStressField);
        d.push_back("totalEnergy = kineticEnergy + strainEnergy (no gravitational potential)");
        d.push_back("deviatoricEnergy = sum m/rho S:S/(4 mu), volumetricEnergy = sum m/rho p^2/(2 K) [J]: the two parts of "
                    "strainEnergy");
    }
    return d;
}

BodySampler::StrainEnergy BodySampler::strainEnergy(const SampledState& s) const
{
    const FieldArray* S = s.fields.find(deviatoricStressField);
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    if (!S) return {nan, nan};
    if (S->components != 6)
        throw FatalError("Bad field", "field '" + std::string(deviatoricStressField) + "' of state " + s.path + " has " +
                                          std::to_string(S->components) + " components, expected 6 (xx yy zz xy yz xz)",
                         SourceLocation{s.path});
    const FieldArray& body = stateField(s, fieldName::body);
    const FieldArray& mass = stateField(s, fieldName::mass);
    const FieldArray& rho = stateField(s, fieldName::density);
    const FieldArray& p = stateField(s, fieldName::pressure);
    StrainEnergy energy{0, 0};
    for (std::size_t i = 0; i < body.count(); ++i)
    {
        if (valueAsDouble(body, 0, i) != body_) continue;
        const SymMat3T<double> Si(valueAsDouble(*S, 0, i), valueAsDouble(*S, 1, i), valueAsDouble(*S, 2, i),
                                  valueAsDouble(*S, 3, i), valueAsDouble(*S, 4, i), valueAsDouble(*S, 5, i));
        const double mi = valueAsDouble(mass, 0, i), rhoi = valueAsDouble(rho, 0, i);
        energy.deviatoric += deviatoricEnergy(mi, rhoi, Si, mu_);
        energy.volumetric += volumetricEnergy(mi, rhoi, valueAsDouble(p, 0, i), K_);
    }
    return energy;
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
        for (int k = 0; k < 3; ++k)
        {
            const double x = valueAsDouble(pos, k, i);
            c[k] += mi * x;
            lo[k] = n ? std::min(lo[k], x) : x;
            hi[k] = n ? std::max(hi[k], x) : x;
        }
        m += mi;
        ke += kineticEnergy(mi, Vec3T<double>(valueAsDouble(vel, 0, i), valueAsDouble(vel, 1, i), valueAsDouble(vel, 2, i)));
        ++n;
    }
    if (n == 0 || !(m > 0))
        throw FatalError("Empty body", "probe '" + name() + "': body '" + bodyName_ + "' has no particles of positive mass in state " + s.path,
                         SourceLocation{s.path});
    std::vector<double> row = {c[0] / m, c[1] / m, c[2] / m, lo[0], lo[1], lo[2], hi[0], hi[1], hi[2], ke, m};
    if (solid_)
    {
        const StrainEnergy e = strainEnergy(s);
        const double se = e.deviatoric + e.volumetric;
        for (double v : {se, ke + se, e.deviatoric, e.volumetric}) row.push_back(v);
    }
    return row;
}
}
