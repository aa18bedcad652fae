#include "solverSettings.H"
#include "dictionary/dictionary.H"

namespace sph
{
namespace
{
Vec3T<double> toVec(const std::array<double, 3>& a) { return Vec3T<double>(a[0], a[1], a[2]); }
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

    const Dictionary schemes = Dictionary::readFile(caseDir + "/system/sphSchemes");
    schemes.checkKeywords({"kernel", "hOverDp", "fluid", "densityDiffusion", "viscosity", "artificialViscosity",
                           "timeIntegration", "wall"});
    schemes.getChoiceOr("kernel", {"wendlandC2"}, "wendlandC2");
    s.hOverDp = schemes.getScalarOr("hOverDp", 1.3);
    if (!(s.hOverDp >= 0.5 && s.hOverDp <= 4)) schemes.fail("hOverDp", "hOverDp must be in [0.5, 4]");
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

    const Dictionary props = Dictionary::readFile(caseDir + "/constant/physicalProperties");
    props.checkKeywords({"gravity", "materials"});
    s.gravity = toVec(props.getVectorOr("gravity", {0, 0, 0}, &dimAcceleration));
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
        else fm.rho0 = m.getPositive("rho", &dimDensity);
        if (fm.isFluid)
        {
            if (s.fluidMaterial >= 0)
                mats.fail(name, "only one fluid material per case is supported (already '" +
                                    s.materials[std::size_t(s.fluidMaterial)].name + "')");
            s.fluidMaterial = int(s.materials.size());
        }
        s.materials.push_back(fm);
    }
    if (s.viscous && s.fluidMaterial >= 0 && s.fluid().mu == 0) s.viscous = false;
    return s;
}
}
