#include "readBlockParticlesDict.H"
#include "periodicAxes.H"
#include "readInitialVelocity.H"
#include "dictionary/dictionary.H"
#include <filesystem>

namespace sph
{
namespace
{
Point toPoint(const std::array<double, 3>& a) { return Point(a[0], a[1], a[2]); }

Box readBox(const Dictionary& d)
{
    return Box{toPoint(d.getVector("min", &dimLength)), toPoint(d.getVector("max", &dimLength))};
}

// the sub-dictionaries of an optional group ("fluid", "solids" ...), each checked
template <class F> void forEachBlock(const Dictionary& top, const std::string& group, const F& read)
{
    if (!top.found(group)) return;
    const Dictionary& g = top.subDict(group);
    for (const std::string& name : g.keys())
    {
        if (!g.isDict(name)) g.fail(name, "'" + name + "' in " + group + " must be a sub-dictionary { min (x y z); max (x y z); ... }");
        read(name, g.subDict(name));
    }
}

ZoneSpec readZone(const std::string& name, const Dictionary& d)
{
    d.checkKeywords({"min", "max"});
    return ZoneSpec{name, readBox(d), d.where()};
}

void readMaterials(const std::string& caseDir, BlockParticlesSpec& spec)
{
    const Dictionary props = Dictionary::readFile(caseDir + "/constant/physicalProperties");
    spec.gravity = toPoint(props.getVectorOr("gravity", {0, 0, 0}, &dimAcceleration));
    const Dictionary& mats = props.subDict("materials");
    for (const std::string& name : mats.keys())
    {
        if (!mats.isDict(name)) mats.fail(name, "each material is a sub-dictionary { type fluid|solid; rho ...; }");
        const Dictionary& m = mats.subDict(name);
        MaterialSpec mat;
        mat.name = name;
        mat.type = m.getChoice("type", {"fluid", "solid"}) == "fluid" ? MaterialType::fluid : MaterialType::solid;
        mat.rho0 = m.getPositive("rho", &dimDensity);
        if (m.found("c0")) mat.c0 = m.getPositive("c0", &dimVelocity);
        mat.mu = m.getScalarOr("mu", 0, &dimDynViscosity);
        if (mat.mu < 0) m.fail("mu", "'mu' (dynamic viscosity) must be >= 0");
        if (m.found("E")) mat.E = m.getPositive("E", &dimPressure);
        mat.nu = m.getScalarOr("nu", 0, &dimless);
        if (!(mat.nu > -1 && mat.nu < 0.5)) m.fail("nu", "'nu' (Poisson ratio) must be in (-1, 0.5)");
        mat.where = m.where();
        spec.materials.push_back(mat);
    }
}
}

BlockParticlesSpec readBlockParticlesDict(const std::string& caseDir)
{
    BlockParticlesSpec spec;
    const Dictionary top = Dictionary::readFile(caseDir + "/system/blockParticlesDict");
    top.checkKeywords({"dp", "domain", "fluid", "walls", "solids", "voids", "probes"});

    spec.dp = top.getScalar("dp", &dimLength);
    spec.dpWhere = top.entry("dp").where;
    const Dictionary& domain = top.subDict("domain");
    domain.checkKeywords({"min", "max", "periodic"});
    spec.domain = readBox(domain);
    spec.periodic = readPeriodicAxes(domain);
    spec.domainWhere = domain.where();

    readMaterials(caseDir, spec);
    const std::string schemesPath = caseDir + "/system/sphSchemes";
    if (std::filesystem::exists(schemesPath))
    {
        const Dictionary schemes = Dictionary::readFile(schemesPath);
        spec.hOverDp = schemes.getScalarOr("hOverDp", spec.hOverDp, &dimless);
        if (!(spec.hOverDp > 0)) schemes.fail("hOverDp", "'hOverDp' (smoothing length / dp) must be > 0");
    }

    forEachBlock(top, "fluid", [&](const std::string& name, const Dictionary& d) {
        d.checkKeywords({"min", "max", "material"});
        spec.fluids.push_back(FluidBlockSpec{name, readBox(d), d.getWord("material"), d.where(),
                                             d.entry("material").where});
    });
    forEachBlock(top, "walls", [&](const std::string& name, const Dictionary& d) {
        d.checkKeywords({"type", "min", "max", "layers", "openTop", "material"});
        d.getChoiceOr("type", {"box"}, "box");
        WallBlockSpec w;
        w.name = name;
        w.inner = readBox(d);
        if (d.found("layers"))
        {
            w.layers = int(d.getInt("layers"));
            if (w.layers < 1) d.fail("layers", "'layers' must be an integer >= 1 (or left out for ceil(2h/dp))");
            w.layersWhere = d.entry("layers").where;
        }
        w.openTop = d.getBoolOr("openTop", false);
        if (d.found("material"))
        {
            w.material = d.getWord("material");
            w.materialWhere = d.entry("material").where;
        }
        w.where = d.where();
        spec.walls.push_back(w);
    });
    forEachBlock(top, "solids", [&](const std::string& name, const Dictionary& d) {
        d.checkKeywords({"min", "max", "material", "clamped", "traction", "initialVelocity"});
        SolidBlockSpec s;
        s.name = name;
        s.box = readBox(d);
        s.material = d.getWord("material");
        s.materialWhere = d.entry("material").where;
        s.where = d.where();
        if (d.found("clamped"))
        {
            const Dictionary& c = d.subDict("clamped");
            if (c.found("min") || c.found("max")) s.clamped.push_back(readZone("clamped", c));
            else forEachBlock(d, "clamped", [&](const std::string& z, const Dictionary& zd) {
                s.clamped.push_back(readZone(z, zd));
            });
        }
        forEachBlock(d, "traction", [&](const std::string& z, const Dictionary& zd) {
            zd.checkKeywords({"min", "max", "stress", "rampTime"});
            s.traction.push_back(TractionZoneSpec{z, readBox(zd), zd.getVector("stress", &dimPressure),
                                                  zd.getScalarOr("rampTime", 0, &dimTime), zd.where()});
        });
        if (d.found("initialVelocity")) s.initialVelocity = readInitialVelocity(d.subDict("initialVelocity"));
        spec.solids.push_back(s);
    });
    forEachBlock(top, "voids", [&](const std::string& name, const Dictionary& d) {
        d.checkKeywords({"min", "max"});
        spec.voids.push_back(VoidSpec{name, readBox(d), d.where()});
    });
    forEachBlock(top, "probes", [&](const std::string& name, const Dictionary& d) {
        d.checkKeywords({"position", "body"});
        spec.probes.push_back(ProbeSpec{name, toPoint(d.getVector("position", &dimLength)), d.getWord("body"),
                                        d.where(), d.entry("body").where});
    });
    return spec;
}
}
