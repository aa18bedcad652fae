#include "fragments.H"
#include "caseBodies.H"
#include "fractureSummary.H"
#include "particleGeneration/periodicAxes.H"
#include <algorithm>
#include <filesystem>
#include <numeric>

namespace fs = std::filesystem;

namespace sph
{
namespace
{
// union-find with path halving and union by size
class DisjointSets
{
public:
    explicit DisjointSets(std::size_t n) : parent_(n), size_(n, 1) { std::iota(parent_.begin(), parent_.end(), 0); }
    std::size_t find(std::size_t a)
    {
        while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
        return a;
    }
    void join(std::size_t a, std::size_t b)
    {
        a = find(a);
        b = find(b);
        if (a == b) return;
        if (size_[a] < size_[b]) std::swap(a, b);
        parent_[b] = a;
        size_[a] += size_[b];
    }

private:
    std::vector<std::size_t> parent_, size_;
};

std::vector<std::size_t> allSizes(const FragmentState& s)
{
    std::vector<std::size_t> all;
    for (const BodyFragments& b : s.bodies) all.insert(all.end(), b.sizes.begin(), b.sizes.end());
    std::sort(all.rbegin(), all.rend());
    return all;
}
}

std::vector<std::int64_t> particleOfSlot(const SampledState& state, std::size_t slots, const std::string& source)
{
    const FieldArray& slot = stateField(state, fieldName::springSlot);
    std::vector<std::int64_t> at(slots, -1);
    for (std::size_t i = 0; i < slot.count(); ++i)
    {
        const double s = valueAsDouble(slot, 0, i);
        if (s < 0) continue;
        if (!(s < double(slots)) || at[std::size_t(s)] >= 0)
            throw FatalError("Inconsistent spring slots",
                             "particle " + std::to_string(i) + " of state " + state.path + " has springSlot " +
                                 std::to_string(std::int64_t(s)) +
                                 (s < double(slots) ? ", which another particle has too"
                                                    : ", beyond the " + std::to_string(slots) +
                                                          " slots of the network built from " + source),
                             SourceLocation{state.path});
        at[std::size_t(s)] = std::int64_t(i);
    }
    return at;
}

FragmentSettings readFragmentSettings(const Dictionary& d)
{
    d.checkKeywords({"minParticles", "body", "detachmentReference"});
    FragmentSettings s;
    s.minParticles = d.getIntOr("minParticles", s.minParticles);
    if (s.minParticles < 1) d.fail("minParticles", "minParticles (particles of a fragment) must be >= 1");
    s.bodyName = d.getWordOr("body", "");
    if (d.found("detachmentReference")) s.detachmentReference = d.getPositive("detachmentReference", &dimTime);
    s.dict = d;
    return s;
}

std::size_t FragmentState::fragments() const
{
    std::size_t n = 0;
    for (const BodyFragments& b : bodies) n += b.sizes.size();
    return n;
}

std::size_t FragmentState::debris() const
{
    std::size_t n = 0;
    for (const BodyFragments& b : bodies) n += b.debris;
    return n;
}

std::size_t FragmentState::largest() const
{
    const std::vector<std::size_t> all = allSizes(*this);
    return all.empty() ? 0 : all[0];
}

std::size_t FragmentState::second() const
{
    const std::vector<std::size_t> all = allSizes(*this);
    return all.size() < 2 ? 0 : all[1];
}

const BodyFragments* FragmentState::detachedBody() const
{
    for (const BodyFragments& b : bodies)
        if (b.sizes.size() >= 2) return &b;
    return nullptr;
}

bool hasFragmentFields(const ParticleFields& f)
{
    return f.has(fieldName::referencePosition) && f.has(fieldName::springSlot) &&
           f.has(fieldName::brokenSpringMask) && f.has(fieldName::body);
}

double caseSpringRadius(const SampledState& state, const std::string& caseDir)
{
    double factor = defaultSpringRadiusFactor;
    const std::string schemesPath = (fs::path(caseDir) / "system" / "sphSchemes").string();
    std::error_code ec;
    if (fs::is_regular_file(schemesPath, ec))
    {
        const Dictionary schemes = Dictionary::readFile(schemesPath);
        if (schemes.isDict("solid"))
        {
            const Dictionary& solid = schemes.subDict("solid");
            factor = solid.getScalarOr("springRadius", factor);
            if (!(factor >= 1 && factor < 2.5))
                solid.fail("springRadius", "springRadius (in dp) must be in [1, 2.5): at most 32 springs per particle");
        }
    }
    if (state.meta.attributes.count("dp")) return factor * numericAttribute(state, "dp");
    const Dictionary blocks = Dictionary::readFile((fs::path(caseDir) / "system" / "blockParticlesDict").string());
    return factor * blocks.getPositive("dp", &dimLength);
}

MinimumImage caseMinimumImage(const std::string& caseDir)
{
    const std::string path = (fs::path(caseDir) / "system" / "blockParticlesDict").string();
    std::error_code ec;
    MinimumImage image;
    if (!fs::is_regular_file(path, ec)) return image;
    const Dictionary blocks = Dictionary::readFile(path);
    if (!blocks.isDict("domain")) return image;
    const Dictionary& domain = blocks.subDict("domain");
    const PeriodicAxes axes = readPeriodicAxes(domain);
    if (!axes) return image;
    const std::array<double, 3> lo = domain.getVector("min", &dimLength), hi = domain.getVector("max", &dimLength);
    for (int k = 0; k < 3; ++k)
        if (axes & (1u << k)) image.period[k] = real(hi[k]) - real(lo[k]);
    return image;
}

FragmentAnalysis::FragmentAnalysis(const SampledState& first, const FragmentSettings& settings, double springRadius,
                                   const MinimumImage& image)
    : image_(image), source_(first.path), minParticles_(std::size_t(settings.minParticles))
{
    const std::vector<CaseBody> bodies = caseBodies(first);
    int only = -1;
    if (!settings.bodyName.empty())
    {
        only = bodyIndex(first, settings.dict, "body");
        if (bodies[std::size_t(only)].kind != "solid")
            settings.dict.fail("body", "body '" + settings.bodyName + "' is a " + bodies[std::size_t(only)].kind +
                                           " body; fragments are counted in a solid one");
    }
    analysedIndex_.assign(bodies.size(), -1);
    for (std::size_t b = 0; b < bodies.size(); ++b)
        if (bodies[b].kind == "solid" && (only < 0 || int(b) == only))
        {
            analysedIndex_[b] = int(bodies_.size());
            bodies_.push_back({int(b), bodies[b].name, {}, 0});
        }

    // as the solver's SolidModel::buildNetwork: slots = largest slot + 1
    const FieldArray& slot = stateField(first, fieldName::springSlot);
    const FieldArray& X = stateField(first, fieldName::referencePosition, 3);
    const FieldArray& body = stateField(first, fieldName::body);
    std::size_t slots = 0;
    for (std::size_t i = 0; i < slot.count(); ++i)
        slots = std::max(slots, std::size_t(std::max(0.0, valueAsDouble(slot, 0, i) + 1)));
    const std::vector<std::int64_t> at = particleOfSlot(first, slots, first.path);
    std::vector<real> xs(slots), ys(slots), zs(slots);
    bodyOfSlot_.assign(slots, -1);
    for (std::size_t s = 0; s < slots; ++s)
    {
        if (at[s] < 0) continue;
        const std::size_t i = std::size_t(at[s]);
        xs[s] = real(valueAsDouble(X, 0, i));
        ys[s] = real(valueAsDouble(X, 1, i));
        zs[s] = real(valueAsDouble(X, 2, i));
        bodyOfSlot_[s] = std::int32_t(valueAsDouble(body, 0, i));
    }
    net_ = buildPseudoSpringNetwork(slots, xs.data(), ys.data(), zs.data(), bodyOfSlot_.data(), springRadius, image_);
}

FragmentState FragmentAnalysis::analyse(const SampledState& state) const
{
    const std::size_t slots = net_.particleCount();
    const std::vector<std::int64_t> at = particleOfSlot(state, slots, source_);
    const FieldArray& mask = stateField(state, fieldName::brokenSpringMask);
    auto analysed = [&](std::size_t s) {
        const std::int32_t b = bodyOfSlot_[s];
        return at[s] >= 0 && b >= 0 && std::size_t(b) < analysedIndex_.size() && analysedIndex_[std::size_t(b)] >= 0;
    };
    auto broken = [&](std::size_t s, std::int32_t k) {
        return ((brokenSpringBits(mask, std::size_t(at[s])) >> k) & 1u) != 0;
    };

    DisjointSets sets(slots);
    for (std::size_t s = 0; s < slots; ++s)
    {
        if (!analysed(s)) continue;
        const std::int32_t begin = net_.offsets[s];
        for (std::int32_t k = begin; k < net_.offsets[s + 1]; ++k)
        {
            const std::size_t t = std::size_t(net_.partner[std::size_t(k)]);
            if (t < s || at[t] < 0 || broken(s, k - begin)) continue;  // each spring once, from its lower slot
            const auto tBegin = net_.partner.begin() + net_.offsets[t];
            const auto back = std::lower_bound(tBegin, net_.partner.begin() + net_.offsets[t + 1], std::int32_t(s));
            if (!broken(t, std::int32_t(back - tBegin))) sets.join(s, t);
        }
    }

    std::vector<std::size_t> members(slots, 0);
    for (std::size_t s = 0; s < slots; ++s)
        if (analysed(s)) ++members[sets.find(s)];
    FragmentState result{bodies_};
    for (std::size_t s = 0; s < slots; ++s)
    {
        if (members[s] == 0) continue;  // not a root
        BodyFragments& b = result.bodies[std::size_t(analysedIndex_[std::size_t(bodyOfSlot_[s])])];
        if (members[s] >= minParticles_) b.sizes.push_back(members[s]);
        else b.debris += members[s];
    }
    for (BodyFragments& b : result.bodies) std::sort(b.sizes.rbegin(), b.sizes.rend());
    return result;
}
}
