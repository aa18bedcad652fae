#include "solverSettings.H"
#include "dictionary/dictionary.H"
#include "particleGeneration/periodicAxes.H"
#include "solid/checkedElasticMaterial.H"
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

namespace sph
{
namespace
{
constexpr double inf = std::numeric_limits<double>::infinity();

Vec3T<double> toVec(const std::array<double, 3>& a) { return Vec3T<double>(a[0], a[1], a[2]); }

// 'rampTime' of the traction zones of the solids of blockParticlesDict; the
// solver applies one ramp to all zones
double readTractionRampTime(const Dictionary& blocks)
{
    if (!blocks.found("solids")) return 0;
    const Dictionary& solids = blocks.subDict("solids");
    double ramp = -1;
    std::string first;
    for (const std::string& name : solids.keys())
    {
        if (!solids.isDict(name) || !solids.subDict(name).found("traction")) continue;
        const Dictionary& zones = solids.subDict(name).subDict("traction");
        for (const std::string& zone : zones.keys())
        {
            if (!zones.isDict(zone)) continue;
            const double t = zones.subDict(zone).getScalarOr("rampTime", 0.0, &dimTime);
            if (ramp >= 0 && t != ramp)
                zones.subDict(zone).fail("rampTime", "all traction zones must share one rampTime (zone '" + first +
                                                         "' has " + std::to_string(ramp) + " s)");
            if (ramp < 0) first = name + "/" + zone;
            ramp = t;
        }
    }
    return std::max(ramp, 0.0);
}

struct Coefficient
{
    const char* key;
    double* value;  // default in, read value out
    double max;
};

// An optional term `name { type none|model; key value; ... }` of a scheme:
// absent keeps the defaults, 'type none' sets every coefficient to 0, and
// each given coefficient must lie in [0, max].
void readCoefficients(const Dictionary& parent, const std::string& name, const std::string& model,
                      std::initializer_list<Coefficient> coefficients)
{
    if (!parent.found(name)) return;
    const Dictionary& d = parent.subDict(name);
    std::vector<std::string> keywords{"type"};
    for (const Coefficient& c : coefficients) keywords.push_back(c.key);
    d.checkKeywords(keywords);
    const bool on = d.getChoiceOr("type", {"none", model}, model) == model;
    for (const Coefficient& c : coefficients)
    {
        *c.value = on ? d.getScalarOr(c.key, *c.value) : 0;
        if (!(*c.value >= 0 && *c.value <= c.max))
            d.fail(c.key, std::string(c.key) + " must be >= 0" +
                              (std::isfinite(c.max) ? " and <= " + std::to_string(c.max) : std::string()));
    }
}

void readSolidScheme(const Dictionary& schemes, SolidScheme& s)
{
    if (!schemes.found("solid")) return;
    const Dictionary& d = schemes.subDict("solid");
    d.checkKeywords({"type", "artificialViscosity", "artificialPressure", "hourglassControl", "springRadius", "momentum",
                     "springStrain", "subCycling", "wallContact"});
    d.getChoice("type", {"pseudoSpring"});
    readCoefficients(d, "artificialViscosity", "monaghan", {{"beta1", &s.beta1, inf}, {"beta2", &s.beta2, inf}});
    readCoefficients(d, "artificialPressure", "monaghan", {{"gamma", &s.gamma, inf}});
    // alpha above ~0.25 makes the odd-even mode stiffer than the time step allows
    readCoefficients(d, "hourglassControl", "ganzenmueller", {{"alpha", &s.hourglassAlpha, 0.25}});
    if (d.found("momentum"))
    {
        const Dictionary& m = d.subDict("momentum");
        m.checkKeywords({"type"});
        s.momentum = m.getChoice("type", {"paper", "conservative"}) == "paper" ? SolidMomentumForm::paper
                                                                              : SolidMomentumForm::conservative;
    }
    if (d.found("springStrain"))
    {
        const Dictionary& m = d.subDict("springStrain");
        m.checkKeywords({"type"});
        s.springStrain = m.getChoice("type", {"elongation", "particleStrain"}) == "elongation"
                             ? SpringStrainMeasure::elongation
                             : SpringStrainMeasure::particleStrain;
    }
    if (d.found("subCycling"))
    {
        const Dictionary& c = d.subDict("subCycling");
        c.checkKeywords({"type", "maxSubSteps"});
        s.subCycling = c.getChoice("type", {"none", "heldFluidForce"}) == "heldFluidForce";
        const long k = c.getIntOr("maxSubSteps", s.maxSubSteps);
        if (k < 1 || k > 100000) c.fail("maxSubSteps", "maxSubSteps must be in [1, 100000]");
        s.maxSubSteps = int(k);
    }
    if (d.found("wallContact"))
    {
        const Dictionary& c = d.subDict("wallContact");
        c.checkKeywords({"type"});
        s.wallContact = c.getChoice("type", {"none", "noPenetration"}) == "noPenetration";
    }
    s.springRadius = d.getScalarOr("springRadius", s.springRadius);
    if (!(s.springRadius >= 1 && s.springRadius < 2.5))
        d.fail("springRadius", "springRadius (in dp) must be in [1, 2.5): at most 32 springs per particle");
}
}

bool SolverSettings::hasSolidMaterial() const
{
    return std::any_of(materials.begin(), materials.end(), [](const Material& m) { return !m.isFluid; });
}

bool SolverSettings::anyFracture() const
{
    return std::any_of(materials.begin(), materials.end(), [](const Material& m) { return m.fractures(); });
}

double SolverSettings::maxSolidWaveSpeed() const
{
    double c = 0;
    for (const Material& m : materials)
        if (!m.isFluid) c = std::max(c, double(ElasticMaterial::from(real(m.E), real(m.nu), real(m.rho0)).longitudinalWaveSpeed()));
    return c;
}

SolverSettings readSolverSettings(const std::string& caseDir)
{
    SolverSettings s;
    s.caseDir = caseDir;

    const Dictionary blocks = Dictionary::readFile(caseDir + "/system/blockParticlesDict");
    s.dp = blocks.getPositive("dp", &dimLength);
    const Dictionary& domain = blocks.subDict("domain");
    s.domainMin = toVec(domain.getVector("min", &dimLength));
    s.domainMax = toVec(domain.getVector("max", &dimLength));
    s.periodic = readPeriodicAxes(domain);
    s.tractionRampTime = readTractionRampTime(blocks);

    const Dictionary schemes = Dictionary::readFile(caseDir + "/system/sphSchemes");
    schemes.checkKeywords({"kernel", "hOverDp", "fluid", "densityDiffusion", "viscosity", "artificialViscosity",
                           "solid", "neighbourSearch"});
    schemes.getChoiceOr("kernel", {"wendlandC2"}, "wendlandC2");
    s.hOverDp = schemes.getScalarOr("hOverDp", 1.3);
    if (!(s.hOverDp >= 0.5 && s.hOverDp <= 4)) schemes.fail("hOverDp", "hOverDp must be in [0.5, 4]");
    if (schemes.found("neighbourSearch"))
    {
        const Dictionary& n = schemes.subDict("neighbourSearch");
        n.checkKeywords({"cellsPerSupport"});
        const long c = n.getIntOr("cellsPerSupport", s.cellsPerSupport);
        if (c < 1 || c > 3)
            n.fail("cellsPerSupport", "cellsPerSupport must be 1, 2 or 3 (cells of edge 2h, h or 2h/3)");
        s.cellsPerSupport = int(c);
    }
    if (schemes.found("fluid"))
    {
        const Dictionary& f = schemes.subDict("fluid");
        f.checkKeywords({"type"});
        const std::string t = f.getChoice("type", {"freeFall", "weaklyCompressible"});
        s.fluidModel = t == "freeFall" ? FluidModel::freeFall : FluidModel::weaklyCompressible;
    }
    if (schemes.found("densityDiffusion"))
    {
        const Dictionary& d = schemes.subDict("densityDiffusion");
        d.checkKeywords({"type", "delta"});
        const std::string t = d.getChoice("type", {"none", "molteniColagrossi", "fourtakas"});
        s.densityDiffusion = t == "none" ? DensityDiffusion::none
                           : t == "molteniColagrossi" ? DensityDiffusion::molteniColagrossi
                                                      : DensityDiffusion::fourtakas;
        s.delta = d.getScalarOr("delta", s.delta);
        if (s.delta < 0) d.fail("delta", "delta must be >= 0");
        if (s.delta == 0) s.densityDiffusion = DensityDiffusion::none;
    }
    if (schemes.found("viscosity"))
    {
        const Dictionary& d = schemes.subDict("viscosity");
        d.checkKeywords({"type"});
        s.viscous = d.getChoice("type", {"none", "laminar"}) == "laminar";
    }
    if (schemes.found("artificialViscosity"))
    {
        const Dictionary& d = schemes.subDict("artificialViscosity");
        d.checkKeywords({"type", "beta1", "beta2"});
        s.artificialViscosity = d.getChoice("type", {"none", "monaghan"}) == "monaghan";
        s.beta1 = d.getScalarOr("beta1", s.beta1);
        s.beta2 = d.getScalarOr("beta2", s.beta2);
        if (s.beta1 < 0) d.fail("beta1", "beta1 must be >= 0");
        if (s.beta2 < 0) d.fail("beta2", "beta2 must be >= 0");
        if (s.beta1 == 0 && s.beta2 == 0) s.artificialViscosity = false;
    }

    readSolidScheme(schemes, s.solid);
    if (s.solid.springRadius >= 2 * s.hOverDp)
        schemes.fail("solid", "the spring radius " + std::to_string(s.solid.springRadius) +
                                  " dp must lie inside the kernel support 2h = " + std::to_string(2 * s.hOverDp) + " dp");

    const Dictionary props = Dictionary::readFile(caseDir + "/constant/physicalProperties");
    props.checkKeywords({"gravity", "materials"});
    s.gravity = toVec(props.getVectorOr("gravity", {0, 0, 0}, &dimAcceleration));
    // the water's potential energy (its audit) and the hydrostatic start need
    // a height that a periodic wrap does not change
    const double g[3] = {s.gravity.x, s.gravity.y, s.gravity.z};
    for (int k = 0; k < 3; ++k)
        if ((s.periodic & (1u << k)) && g[k] != 0)
            props.fail("gravity", std::string("gravity has a component along the periodic axis ") + "xyz"[k] +
                                      " (system/blockParticlesDict, domain/periodic); it must be normal to the periodic axes");
    const Dictionary& mats = props.subDict("materials");
    for (const std::string& name : mats.keys())
    {
        if (!mats.isDict(name)) mats.fail(name, "each material is a sub-dictionary { type fluid|solid; ... }");
        const Dictionary& m = mats.subDict(name);
        const std::string type = m.getChoice("type", {"fluid", "solid"});
        Material fm;
        fm.name = name;
        fm.isFluid = type == "fluid";
        if (fm.isFluid)
        {
            m.checkKeywords({"type", "rho", "c0", "mu"});
            fm.rho0 = m.getPositive("rho", &dimDensity);
            fm.c0 = m.getPositive("c0", &dimVelocity);
            fm.mu = m.getScalarOr("mu", 0.0, &dimDynViscosity);
            if (fm.mu < 0) m.fail("mu", "viscosity must be >= 0");
        }
        else
        {
            m.checkKeywords({"type", "rho", "E", "nu", "failureStrain"});
            fm.rho0 = m.getPositive("rho", &dimDensity);
            fm.E = m.getPositive("E", &dimPressure);
            fm.nu = m.getScalar("nu", &dimless);
            checkedElasticMaterial(fm.E, fm.nu, fm.rho0, name, m.where());
            fm.failureStrain = m.getScalarOr("failureStrain", 0.0, &dimless);
            if (!(fm.failureStrain >= 0 && fm.failureStrain < 1))
                m.fail("failureStrain", "failureStrain must be in [0, 1) (0 or absent: no fracture)");
        }
        if (fm.isFluid)
        {
            if (s.fluidMaterial >= 0)
                mats.fail(name, "only one fluid material per case is supported (already '" +
                                    s.materials[std::size_t(s.fluidMaterial)].name + "')");
            s.fluidMaterial = int(s.materials.size());
        }
        s.materials.push_back(fm);
    }
    // a solid's springs join across a periodic face through the nearest image
    // (sphCore/minimumImage.H), which needs one image within the spring radius
    const double extent[3] = {s.domainMax.x - s.domainMin.x, s.domainMax.y - s.domainMin.y,
                              s.domainMax.z - s.domainMin.z};
    for (int k = 0; k < 3; ++k)
        if (s.hasSolidMaterial() && (s.periodic & (1u << k)) && !(extent[k] > 2 * s.solid.springRadius * s.dp))
            domain.fail("periodic", std::string("the period along ") + "xyz"[k] + ", " + std::to_string(extent[k]) +
                                        " m, must exceed twice the solid's spring radius (2 x " +
                                        std::to_string(s.solid.springRadius) + " dp = " +
                                        std::to_string(2 * s.solid.springRadius * s.dp) +
                                        " m) for its springs across the periodic face");
    if (s.viscous && s.fluidMaterial >= 0 && s.fluid().mu == 0) s.viscous = false;
    if (s.solid.subCycling && !s.hasWater())
        schemes.subDict("solid").subDict("subCycling").fail(
            "type", "heldFluidForce sub-cycles the solid inside the steps of the water: it needs a fluid material "
                    "and fluid { type weaklyCompressible; } (use 'type none' otherwise)");
    return s;
}
}
