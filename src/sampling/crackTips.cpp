#include "crackTips.H"
#include "fractureSummary.H"
#include "stateFieldAccess.H"
#include "sphCore/particleKind.H"
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>

namespace sph
{
namespace
{
using V3 = std::array<double, 3>;

double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

std::string vectorText(const V3& v)
{
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%g %g %g)", v[0], v[1], v[2]);
    return buf;
}

V3 unitVector(const Dictionary& d, const std::string& key)
{
    const V3 v = d.getVector(key);
    const double n = std::sqrt(dot(v, v));
    if (!(n > 0) || !std::isfinite(n)) d.fail(key, "expected a non-zero finite vector, got " + vectorText(v));
    return {v[0] / n, v[1] / n, v[2] / n};
}

struct Damaged
{
    V3 x;
    double s, y;
};

// point 2 of crackTips.H: the clusters of one slice
std::vector<CrackCluster> clustersOf(std::vector<Damaged>& ps, double gap, std::size_t minParticles)
{
    std::sort(ps.begin(), ps.end(), [](const Damaged& a, const Damaged& b) { return a.y < b.y; });
    std::vector<CrackCluster> out;
    std::size_t first = 0;
    for (std::size_t i = 1; i <= ps.size(); ++i)
    {
        if (i < ps.size() && ps[i].y - ps[i - 1].y <= gap) continue;
        if (i - first >= minParticles)
        {
            CrackCluster c;
            c.particles = i - first;
            c.sMax = ps[first].s;
            c.yMin = ps[first].y;
            c.yMax = ps[i - 1].y;
            for (std::size_t j = first; j < i; ++j)
            {
                for (int k = 0; k < 3; ++k) c.mean[k] += ps[j].x[k];
                c.sMax = std::max(c.sMax, ps[j].s);
            }
            for (int k = 0; k < 3; ++k) c.mean[k] /= double(c.particles);
            out.push_back(c);
        }
        first = i;
    }
    return out;
}

// point 4 of crackTips.H
std::vector<CrackTip> tipsOf(const std::vector<CrackSlice>& slices, const CrackTipSettings& cs, double gap)
{
    struct Chain
    {
        long slice;
        double yMin, yMax;
    };
    std::vector<Chain> chains;
    std::vector<CrackTip> tips;
    for (auto sl = slices.rbegin(); sl != slices.rend(); ++sl)
    {
        std::vector<Chain> next = chains;
        for (const CrackCluster& c : sl->clusters)
        {
            bool continues = false;
            for (std::size_t k = 0; k < chains.size(); ++k)
            {
                const Chain& ch = chains[k];
                const double apart = std::max(c.yMin - ch.yMax, ch.yMin - c.yMax);
                if (ch.slice - sl->index > 2 || apart > gap) continue;
                if (next[k].slice != sl->index) next[k] = {sl->index, c.yMin, c.yMax};
                else next[k] = {sl->index, std::min(next[k].yMin, c.yMin), std::max(next[k].yMax, c.yMax)};
                continues = true;
            }
            if (continues) continue;
            next.push_back({sl->index, c.yMin, c.yMax});
            CrackTip t;
            const double shift = c.sMax - dot({c.mean[0] - cs.origin[0], c.mean[1] - cs.origin[1],
                                               c.mean[2] - cs.origin[2]}, cs.direction);
            for (int k = 0; k < 3; ++k) t.position[k] = c.mean[k] + shift * cs.direction[k];
            t.length = c.sMax;
            tips.push_back(t);
        }
        chains = next;
    }
    std::stable_sort(tips.begin(), tips.end(), [](const CrackTip& a, const CrackTip& b) { return a.length > b.length; });
    return tips;
}

// the entry of the largest tip speed (the first of equals), nullptr if none has one
const CrackHistoryEntry* fastest(const std::vector<CrackHistoryEntry>& entries)
{
    const CrackHistoryEntry* best = nullptr;
    for (const CrackHistoryEntry& e : entries)
        if (e.hasSpeed && (!best || e.tipSpeed > best->tipSpeed)) best = &e;
    return best;
}
}

CrackTipSettings readCrackTipSettings(const Dictionary& d, double damageThreshold)
{
    d.checkKeywords({"body", "origin", "direction", "branchAxis", "sliceWidth", "gap", "minParticles", "dp",
                     "rayleighSpeed", "initiationReference", "branchingReference"});
    CrackTipSettings s;
    s.damageThreshold = damageThreshold;
    s.bodyName = d.getWordOr("body", "");
    s.origin = d.getVector("origin", &dimLength);
    s.direction = unitVector(d, "direction");
    s.branchAxis = unitVector(d, "branchAxis");
    if (std::fabs(dot(s.direction, s.branchAxis)) > 1e-6)
        d.fail("branchAxis", "expected a vector normal to direction " + vectorText(s.direction) +
                                 " (the in-plane axis across the crack along which branches separate)");
    s.sliceWidth = d.getScalarOr("sliceWidth", s.sliceWidth);
    if (!(s.sliceWidth > 0)) d.fail("sliceWidth", "expected a slice width > 0 (in dp)");
    s.gap = d.getScalarOr("gap", s.gap);
    if (!(s.gap > 1))
        d.fail("gap", "expected a gap > 1 (in dp): neighbours of one crack are 1 dp apart and must stay one branch");
    const long minParticles = d.getIntOr("minParticles", long(s.minParticles));
    if (minParticles < 1) d.fail("minParticles", "expected an integer >= 1");
    s.minParticles = std::size_t(minParticles);
    if (d.found("dp")) s.dp = d.getPositive("dp", &dimLength);
    if (d.found("rayleighSpeed")) s.rayleighSpeed = d.getPositive("rayleighSpeed", &dimVelocity);
    if (d.found("initiationReference")) s.initiationReference = d.getPositive("initiationReference", &dimTime);
    if (d.found("branchingReference")) s.branchingReference = d.getPositive("branchingReference", &dimTime);
    return s;
}

CrackTipState analyseCrackTips(const ParticleFields& fields, const CrackTipSettings& cs, double dp)
{
    if (!(dp > 0) || !std::isfinite(dp))
        throw FatalError("Bad particle spacing", "the crack-tip analysis needs a particle spacing dp > 0, got " +
                                                     std::to_string(dp));
    const FieldArray& x = fields.field(fieldName::position);
    const FieldArray& damage = fields.field(damageFieldName);
    const FieldArray* kind = fields.find(fieldName::kind);
    const FieldArray* body = cs.body >= 0 ? &fields.field(fieldName::body) : nullptr;
    const double width = cs.sliceWidth * dp, gap = cs.gap * dp, r2 = std::pow(crackInitiationRadius * dp, 2);

    CrackTipState st;
    std::map<long, std::vector<Damaged>> bySlice;
    for (std::size_t i = 0; i < fields.count(); ++i)
    {
        if (kind && valueAsDouble(*kind, 0, i) != double(std::int8_t(ParticleKind::solid))) continue;
        if (body && valueAsDouble(*body, 0, i) != double(cs.body)) continue;
        if (!(valueAsDouble(damage, 0, i) > cs.damageThreshold)) continue;
        Damaged p;
        V3 r;
        for (int k = 0; k < 3; ++k)
        {
            p.x[k] = valueAsDouble(x, k, i);
            r[k] = p.x[k] - cs.origin[k];
        }
        p.s = dot(r, cs.direction);
        p.y = dot(r, cs.branchAxis);
        if (p.s * p.s + p.y * p.y <= r2) st.initiated = true;
        if (p.s < -dp) continue;
        ++st.damagedAhead;
        bySlice[long(std::floor((p.s + dp) / width))].push_back(p);
    }
    for (auto& [index, ps] : bySlice)
    {
        CrackSlice sl;
        sl.index = index;
        sl.sBegin = -dp + double(index) * width;
        sl.sEnd = sl.sBegin + width;
        sl.clusters = clustersOf(ps, gap, cs.minParticles);
        if (sl.clusters.empty()) continue;
        for (const CrackCluster& c : sl.clusters) st.damagedLength = std::max(st.damagedLength, c.sMax);
        st.slices.push_back(std::move(sl));
    }
    for (std::size_t k = 0; k < st.slices.size(); ++k)
        if (st.slices[k].sEnd > st.damagedLength / 2 || k + 1 == st.slices.size())
            st.branches = std::max(st.branches, int(st.slices[k].clusters.size()));
    st.tips = tipsOf(st.slices, cs, gap);
    return st;
}

const CrackHistoryEntry& CrackHistory::add(double time, CrackTipState state)
{
    if (!entries_.empty() && !(time > entries_.back().time))
        throw FatalError("Crack history out of order", "state at time " + std::to_string(time) +
                                                           " does not follow the last one at " +
                                                           std::to_string(entries_.back().time));
    CrackHistoryEntry e{time, std::move(state), false, 0};
    if (!entries_.empty() && entries_.back().state.hasTip() && e.state.hasTip())
    {
        const CrackHistoryEntry& prev = entries_.back();
        const V3& lead = e.state.leadingTip().position;
        double nearest = -1;
        for (const CrackTip& t : prev.state.tips)
        {
            const V3 d{lead[0] - t.position[0], lead[1] - t.position[1], lead[2] - t.position[2]};
            const double dist = std::sqrt(dot(d, d));
            if (nearest < 0 || dist < nearest) nearest = dist;
        }
        e.hasSpeed = true;
        e.tipSpeed = nearest / (time - prev.time);
    }
    entries_.push_back(std::move(e));
    return entries_.back();
}

std::optional<double> CrackHistory::initiationTime() const
{
    for (const CrackHistoryEntry& e : entries_)
        if (e.state.initiated) return e.time;
    return std::nullopt;
}

std::optional<double> CrackHistory::branchingTime() const
{
    for (std::size_t k = 0; k < entries_.size(); ++k)
        if (entries_[k].state.branches >= 2 && (k + 1 == entries_.size() || entries_[k + 1].state.branches >= 2))
            return entries_[k].time;
    return std::nullopt;
}

std::optional<double> CrackHistory::maxTipSpeed() const
{
    const CrackHistoryEntry* e = fastest(entries_);
    return e ? std::optional<double>(e->tipSpeed) : std::nullopt;
}

std::optional<double> CrackHistory::maxTipSpeedTime() const
{
    const CrackHistoryEntry* e = fastest(entries_);
    return e ? std::optional<double>(e->time) : std::nullopt;
}

double CrackHistory::finalCrackLength() const
{
    return entries_.empty() ? 0.0 : entries_.back().state.crackLength();
}
}
