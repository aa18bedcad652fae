#include "caseBodies.H"
#include "sphCore/fatalError.H"
#include <sstream>

namespace sph
{
namespace
{
std::vector<std::string> words(const std::string& s)
{
    std::istringstream is(s);
    std::vector<std::string> w;
    for (std::string x; is >> x;) w.push_back(x);
    return w;
}
}

std::vector<CaseBody> caseBodies(const SampledState& s)
{
    const auto names = s.meta.attributes.find("bodies");
    if (names == s.meta.attributes.end())
        throw FatalError("Missing body table", "state " + s.path +
                                                   " has no 'bodies' attribute (written by blockParticles)",
                         SourceLocation{s.path});
    const auto kinds = s.meta.attributes.find("bodyKinds");
    const std::vector<std::string> n = words(names->second);
    const std::vector<std::string> k = kinds == s.meta.attributes.end() ? std::vector<std::string>{} : words(kinds->second);
    std::vector<CaseBody> bodies;
    for (std::size_t b = 0; b < n.size(); ++b) bodies.push_back({n[b], b < k.size() ? k[b] : std::string("unknown")});
    return bodies;
}

int bodyIndex(const SampledState& s, const Dictionary& dict, const std::string& key)
{
    const std::string name = dict.getWord(key);
    const std::vector<CaseBody> bodies = caseBodies(s);
    std::vector<std::string> names;
    for (std::size_t b = 0; b < bodies.size(); ++b)
    {
        if (bodies[b].name == name) return int(b);
        names.push_back(bodies[b].name);
    }
    std::string list;
    for (const CaseBody& b : bodies) list += " " + b.name + " (" + b.kind + ")";
    const std::string near = nearestWord(name, names);
    dict.fail(key, "unknown body '" + name + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                       "; the bodies of the case (" + s.path + ") are:" + list);
}

ParticleKind readPhase(const Dictionary& dict, const std::string& key, ParticleKind deflt)
{
    const std::string w = dict.getChoiceOr(key, {"fluid", "wall", "solid"}, particleKindName(deflt));
    return w == "fluid" ? ParticleKind::fluid : (w == "wall" ? ParticleKind::wall : ParticleKind::solid);
}
}
