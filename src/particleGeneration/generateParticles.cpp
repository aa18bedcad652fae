#include "generateParticles.H"
#include "fluid/taitEos.H"
#include <cmath>
#include <cstdio>
#include <limits>

namespace sph
{
namespace
{
const char* const badGeometry = "Bad geometry";

std::string str(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

std::string str(const Point& p) { return "(" + str(p.x) + " " + str(p.y) + " " + str(p.z) + ")"; }

// A body under construction: its lattice sites and the region it claims
struct BodyBuild
{
    BodyInfo info;
    SourceLocation where;
    std::string what;          // "fluid block 'column'" for messages
    Box region;                // fluid/solid: the box; wall: the outer box
    Box inner;                 // wall only: the inner (fluid-side) box
    std::vector<Point> sites;  // kept particles
    double rho0 = 0;

    bool claims(const Point& p, double tol) const
    {
        if (!region.containsOpen(p, tol)) return false;
        return info.kind != ParticleKind::wall || !inner.containsOpen(p, tol);
    }
};

void checkBox(const Box& b, const std::string& what, const SourceLocation& where)
{
    if (!b.isValid())
        throw FatalError(badGeometry, what + ": 'min' " + str(b.min) + " must be below 'max' " +
                                          str(b.max) + " in every component", where);
}

int findMaterial(const BlockParticlesSpec& spec, const std::string& name, MaterialType type,
                 const std::string& what, const SourceLocation& where)
{
    std::string valid;
    for (std::size_t m = 0; m < spec.materials.size(); ++m)
    {
        const MaterialSpec& mat = spec.materials[m];
        if (mat.type != type) continue;
        if (mat.name == name) return int(m);
        valid += " " + mat.name;
    }
    const char* typeName = type == MaterialType::fluid ? "fluid" : "solid";
    for (const MaterialSpec& mat : spec.materials)
        if (mat.name == name)
            throw FatalError(badGeometry, what + ": 'material' " + name + " is not a " + typeName +
                                              " material; " + typeName + " materials in constant/physicalProperties:" +
                                              (valid.empty() ? std::string(" none") : valid), where);
    throw FatalError(badGeometry, what + ": unknown 'material' " + name + "; " + typeName +
                                      " materials in constant/physicalProperties:" +
                                      (valid.empty() ? std::string(" none") : valid), where);
}

void warnIfInexact(std::vector<std::string>& warnings, const Box& b, double dp, const std::string& what)
{
    if (latticeIsExact(b, dp)) return;
    const Point w = b.max - b.min;
    warnings.push_back(what + ": size " + str(w) + " is not a whole number of dp = " + str(dp) +
                       " (" + str(Point(w.x / dp, w.y / dp, w.z / dp)) +
                       "); the lattice starts at min + dp/2 and fills round(size/dp) spacings");
}

// the lattice sites of a block, refusing sizes no device could hold
std::vector<Point> blockSites(const Box& b, double dp, const std::string& what, const SourceLocation& where)
{
    double n = 1;
    for (int k = 0; k < 3; ++k) n *= double(latticeCount(b, dp, k));
    if (n > 2e9)
        throw FatalError(badGeometry, what + " would have " + str(n) + " particles (more than 2e9) with dp = " +
                                          str(dp) + "; check 'dp' and the block's size", where);
    return latticeSites(b, dp);
}

// Along a periodic axis the domain's extent is the period: the lattice must
// tile it (a whole number of dp, so the spacing across the seam is dp) and
// it must exceed the kernel support 2h.
void checkPeriods(const BlockParticlesSpec& spec, double h)
{
    for (int k = 0; k < 3; ++k)
    {
        if (!(spec.periodic & (1u << k))) continue;
        const double period = spec.domain.max[k] - spec.domain.min[k], cells = period / spec.dp;
        const std::string axis(1, "xyz"[k]);
        if (std::fabs(cells - std::round(cells)) > 1e-6 * std::max(1.0, cells))
            throw FatalError(badGeometry, "domain: the period along " + axis + " (" + str(period) +
                                              " m, from 'min' to 'max') must be a whole number of dp = " + str(spec.dp) +
                                              " (it is " + str(cells) + "), so that the lattice tiles it",
                             spec.domainWhere);
        if (!(period > 2 * h))
            throw FatalError(badGeometry, "domain: the period along " + axis + " (" + str(period) +
                                              " m) must exceed the kernel support 2h = " + str(2 * h) + " m",
                             spec.domainWhere);
    }
}

// outside the domain across a face that is not periodic
bool outsideBoundedFace(const Point& p, const Box& domain, unsigned periodic, double tol)
{
    for (int k = 0; k < 3; ++k)
        if (!(periodic & (1u << k)) && (p[k] < domain.min[k] - tol || p[k] > domain.max[k] + tol)) return true;
    return false;
}

// depth below the highest face of box along gravity (0 without gravity)
double depthBelowSurface(const Point& p, const Box& box, const Point& g)
{
    const double gn = norm(g);
    if (gn == 0) return 0;
    double d = 0;
    for (int k = 0; k < 3; ++k)
    {
        const double gk = g[k] / gn;
        d += gk * p[k] - std::fmin(gk * box.min[k], gk * box.max[k]);
    }
    return d;
}
}

int wallLayers(const WallBlockSpec& wall, double hOverDp)
{
    return wall.layers > 0 ? wall.layers : int(std::ceil(2 * hOverDp - 1e-9));
}

GeneratedCase generateParticles(const BlockParticlesSpec& spec)
{
    const double dp = spec.dp;
    if (!(dp > 0) || !std::isfinite(dp))
        throw FatalError(badGeometry, "'dp' (particle spacing) must be a number > 0, got " + str(dp), spec.dpWhere);
    if (!(spec.hOverDp > 0))
        throw FatalError(badGeometry, "'hOverDp' (smoothing length / dp) must be > 0, got " + str(spec.hOverDp));
    checkBox(spec.domain, "domain", spec.domainWhere);
    checkPeriods(spec, spec.hOverDp * dp);
    const double tol = 1e-6 * dp;

    GeneratedCase out;
    out.dp = dp;
    out.h = spec.hOverDp * dp;
    out.domain = spec.domain;
    out.periodic = spec.periodic;
    for (const MaterialSpec& m : spec.materials) out.materials.push_back(m.name);

    // ---- bodies: fluids, walls, solids ------------------------------------
    std::vector<BodyBuild> bodies;
    auto addBody = [&](const std::string& name, ParticleKind kind, const std::string& what,
                       const Box& region, const SourceLocation& where, int material) -> BodyBuild& {
        if (!region.overlaps(spec.domain, tol))
            throw FatalError(badGeometry, what + " " + str(region.min) + " - " + str(region.max) +
                                              " lies outside the domain " + str(spec.domain.min) + " - " +
                                              str(spec.domain.max), where);
        BodyBuild b;
        b.info.name = name;
        b.info.kind = kind;
        b.info.material = material;
        b.what = what;
        b.region = region;
        b.where = where;
        b.rho0 = spec.materials[material].rho0;
        bodies.push_back(std::move(b));
        return bodies.back();
    };

    for (const FluidBlockSpec& f : spec.fluids)
    {
        const std::string what = "fluid block '" + f.name + "'";
        checkBox(f.box, what, f.where);
        const int m = findMaterial(spec, f.material, MaterialType::fluid, what, f.materialWhere);
        if (!(spec.materials[m].c0 > 0))
            throw FatalError(badGeometry, "fluid material '" + f.material +
                                              "' needs 'c0' (sound speed [m/s], > 0) for the equation of state",
                             spec.materials[m].where);
        BodyBuild& b = addBody(f.name, ParticleKind::fluid, what, f.box, f.where, m);
        b.sites = blockSites(f.box, dp, what, f.where);
        warnIfInexact(out.warnings, f.box, dp, what);
    }
    for (const WallBlockSpec& w : spec.walls)
    {
        const std::string what = "wall block '" + w.name + "'";
        checkBox(w.inner, what, w.where);
        if (w.layers < 0)
            throw FatalError(badGeometry, what + ": 'layers' must be >= 1, got " + std::to_string(w.layers),
                             w.layersWhere);
        int m;
        if (!w.material.empty()) m = findMaterial(spec, w.material, MaterialType::fluid, what, w.materialWhere);
        else if (!spec.fluids.empty()) m = bodies.front().info.material;
        else
            throw FatalError(badGeometry, what + ": there is no fluid block to take the wall's 'material' from; "
                                                 "give 'material' (a fluid material) in the wall block", w.where);
        const int layers = wallLayers(w, spec.hOverDp);
        if (layers + 0.5 < 2 * spec.hOverDp - 1e-9)
            out.warnings.push_back(what + ": " + std::to_string(layers) + " layers do not fill the kernel support 2h = " +
                                   str(2 * spec.hOverDp) + " dp of the fluid next to the wall");
        const double t = layers * dp;
        Box outer{w.inner.min - Point(t, t, t), w.inner.max + Point(t, t, w.openTop ? 0.0 : t)};
        BodyBuild& b = addBody(w.name, ParticleKind::wall, what, outer, w.where, m);
        b.inner = w.inner;
        for (const Point& p : blockSites(outer, dp, what, w.where))
            if (!w.inner.containsOpen(p, tol)) b.sites.push_back(p);
        warnIfInexact(out.warnings, w.inner, dp, what);
    }
    const std::size_t firstSolid = bodies.size();
    for (const SolidBlockSpec& s : spec.solids)
    {
        const std::string what = "solid block '" + s.name + "'";
        checkBox(s.box, what, s.where);
        const int m = findMaterial(spec, s.material, MaterialType::solid, what, s.materialWhere);
        for (std::size_t o = firstSolid; o < bodies.size(); ++o)
            if (bodies[o].region.overlaps(s.box, tol))
                throw FatalError(badGeometry, what + " overlaps " + bodies[o].what +
                                                  "; solids must not share volume", s.where);
        BodyBuild& b = addBody(s.name, ParticleKind::solid, what, s.box, s.where, m);
        b.sites = blockSites(s.box, dp, what, s.where);
        warnIfInexact(out.warnings, s.box, dp, what);
    }

    // ---- precedence, voids, domain -----------------------------------------
    for (const VoidSpec& v : spec.voids)
    {
        checkBox(v.box, "void '" + v.name + "'", v.where);
        out.voids.push_back(VoidInfo{v.name, 0});
    }
    auto rank = [](ParticleKind k) { return k == ParticleKind::solid ? 2 : (k == ParticleKind::wall ? 1 : 0); };
    for (std::size_t b = 0; b < bodies.size(); ++b)
    {
        BodyBuild& body = bodies[b];
        std::vector<Point> kept;
        kept.reserve(body.sites.size());
        std::size_t outsideBounded = 0;  // walls across a periodic face are not made, and not missed
        for (const Point& p : body.sites)
        {
            bool removed = false;
            for (std::size_t v = 0; v < spec.voids.size() && !removed; ++v)
                if (spec.voids[v].box.containsClosed(p, tol)) { ++out.voids[v].removed; removed = true; }
            for (std::size_t o = 0; o < bodies.size() && !removed; ++o)
            {
                if (o == b) continue;
                const int ro = rank(bodies[o].info.kind), rb = rank(body.info.kind);
                const bool higher = ro > rb || (ro == rb && o < b);
                if (higher && bodies[o].claims(p, tol)) removed = true;
            }
            if (removed) continue;
            if (!spec.domain.containsClosed(p, tol))
            {
                ++body.info.removedOutsideDomain;
                outsideBounded += outsideBoundedFace(p, spec.domain, spec.periodic, tol);
                continue;
            }
            kept.push_back(p);
        }
        if (kept.empty())
            throw FatalError(badGeometry, body.what + " has no particles: " +
                                              (body.sites.empty() ? "it is thinner than dp = " + str(dp)
                                                                  : "all were removed by voids, higher-precedence blocks or the domain"),
                             body.where);
        body.sites.swap(kept);
        body.info.particles = body.sites.size();
        if (body.info.kind == ParticleKind::wall && outsideBounded > 0)
            out.warnings.push_back(body.what + ": " + std::to_string(outsideBounded) +
                                   " of its particles lie outside the domain and are not made, so the wall is "
                                   "thinner there than its layers (or missing): widen the domain if the fluid "
                                   "can reach that side");
    }
    for (std::size_t v = 0; v < spec.voids.size(); ++v)
        if (out.voids[v].removed == 0)
            out.warnings.push_back("void '" + spec.voids[v].name + "' removes no particle");

    // ---- fields -------------------------------------------------------------
    std::size_t n = 0;
    for (const BodyBuild& b : bodies) n += b.sites.size();
    bool anyTraction = false;
    for (const SolidBlockSpec& s : spec.solids) anyTraction |= !s.traction.empty();

    ParticleFields& pf = out.particles;
    pf.resize(n);
    real* pos = pf.add<real>(fieldName::position, 3);
    real* vel = pf.add<real>(fieldName::velocity, 3);
    real* rho = pf.add<real>(fieldName::density);
    real* pres = pf.add<real>(fieldName::pressure);
    real* mass = pf.add<real>(fieldName::mass);
    std::int8_t* kind = pf.add<std::int8_t>(fieldName::kind);
    std::int32_t* bodyIndex = pf.add<std::int32_t>(fieldName::body);
    std::int32_t* material = pf.add<std::int32_t>(fieldName::material);
    std::int32_t* tag = pf.add<std::int32_t>(fieldName::tag);
    std::int64_t* id = pf.add<std::int64_t>(fieldName::id);
    real* traction = anyTraction ? pf.add<real>(tractionStressFieldName, 3) : nullptr;

    std::vector<std::size_t> bodyStart;
    std::size_t i = 0;
    for (std::size_t b = 0; b < bodies.size(); ++b)
    {
        const BodyBuild& body = bodies[b];
        const MaterialSpec& mat = spec.materials[body.info.material];
        const TaitEosT<double> eos(mat.rho0, mat.c0);
        bodyStart.push_back(i);
        for (const Point& p : body.sites)
        {
            for (int k = 0; k < 3; ++k) pos[k * n + i] = real(p[k]);
            double pi = 0, rhoi = mat.rho0;
            if (body.info.kind == ParticleKind::fluid)
            {
                pi = mat.rho0 * norm(spec.gravity) * depthBelowSurface(p, body.region, spec.gravity);
                rhoi = eos.density(pi);  // inverse of eq. (4)
            }
            rho[i] = real(rhoi);
            pres[i] = real(pi);
            mass[i] = real(mat.rho0 * dp * dp * dp);
            kind[i] = std::int8_t(body.info.kind);
            bodyIndex[i] = std::int32_t(b);
            material[i] = std::int32_t(body.info.material);
            id[i] = std::int64_t(i);
            ++i;
        }
    }
    bodyStart.push_back(n);

    // ---- clamped and traction zones, initial velocity of solids --------------
    for (std::size_t s = 0; s < spec.solids.size(); ++s)
    {
        const SolidBlockSpec& solid = spec.solids[s];
        BodyBuild& body = bodies[firstSolid + s];
        const std::size_t i0 = bodyStart[firstSolid + s];
        auto select = [&](const Box& zone, const std::string& what, const SourceLocation& where) {
            checkBox(zone, what, where);
            std::vector<std::size_t> chosen;
            for (std::size_t j = 0; j < body.sites.size(); ++j)
                if (zone.containsClosed(body.sites[j], tol)) chosen.push_back(i0 + j);
            if (chosen.empty())
                throw FatalError(badGeometry, what + " " + str(zone.min) + " - " + str(zone.max) +
                                                  " contains no particle of " + body.what, where);
            return chosen;
        };
        for (const ZoneSpec& z : solid.clamped)
            for (std::size_t j : select(z.box, "clamped zone '" + z.name + "' of " + body.what, z.where))
                if (!(tag[j] & tagClamped)) { tag[j] |= tagClamped; ++body.info.clamped; }
        for (const TractionZoneSpec& z : solid.traction)
        {
            const std::string what = "traction zone '" + z.name + "' of " + body.what;
            if (z.rampTime < 0)
                throw FatalError(badGeometry, what + ": 'rampTime' must be >= 0, got " + str(z.rampTime), z.where);
            TractionZoneInfo info{z.name, z.stress, z.rampTime, 0};
            for (std::size_t j : select(z.box, what, z.where))
            {
                if (tag[j] & tagTraction)
                    throw FatalError(badGeometry, what + " shares particles with another traction zone of " +
                                                      body.what + "; traction zones must not overlap", z.where);
                tag[j] |= tagTraction;
                for (int k = 0; k < 3; ++k) traction[k * n + j] = real(z.stress[k]);
                ++info.particles;
            }
            body.info.traction.push_back(info);
        }
        if (!solid.initialVelocity.atRest())
        {
            body.info.initialVelocity = solid.initialVelocity.description;
            for (std::size_t j = 0; j < body.sites.size(); ++j)
            {
                const std::size_t at = i0 + j;
                if (tag[at] & tagClamped) continue;
                const Point v = solid.initialVelocity.at(body.sites[j]);
                for (int k = 0; k < 3; ++k) vel[k * n + at] = real(v[k]);
                body.info.maxInitialSpeed = std::fmax(body.info.maxInitialSpeed, norm(v));
            }
        }
    }

    // ---- probes --------------------------------------------------------------
    for (const ProbeSpec& probe : spec.probes)
    {
        int b = -1;
        std::string valid;
        for (std::size_t o = 0; o < bodies.size(); ++o)
        {
            if (bodies[o].info.name == probe.body) b = int(o);
            valid += " " + bodies[o].info.name;
        }
        if (b < 0)
            throw FatalError(badGeometry, "probe '" + probe.name + "': unknown 'body' " + probe.body +
                                              "; bodies:" + valid, probe.bodyWhere);
        const BodyBuild& body = bodies[b];
        std::size_t best = 0;
        double bestD2 = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < body.sites.size(); ++j)
        {
            const double d2 = norm2(body.sites[j] - probe.position);
            if (d2 < bestD2) { bestD2 = d2; best = j; }
        }
        const std::size_t j = bodyStart[b] + best;
        tag[j] |= tagProbe;
        ProbeInfo info{probe.name, b, id[j], probe.position, body.sites[best], std::sqrt(bestD2)};
        if (info.distance > dp)
            out.warnings.push_back("probe '" + probe.name + "': the nearest particle of " + body.what + " is " +
                                   str(info.distance) + " m (more than dp) from " + str(probe.position));
        out.probes.push_back(info);
    }

    for (BodyBuild& b : bodies) out.bodies.push_back(std::move(b.info));
    return out;
}
}
