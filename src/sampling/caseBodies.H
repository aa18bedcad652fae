// The body table of a case as blockParticles stores it in the state's string
// attributes: bodies "column tank gate", bodyKinds "fluid wall solid"; the
// "body" field indexes it.
#pragma once
#include "stateFieldAccess.H"
#include "dictionary/dictionary.H"
#include "sphCore/particleKind.H"
#include <string>
#include <vector>

namespace sph
{
struct CaseBody
{
    std::string name;
    std::string kind;  // "fluid", "wall" or "solid"
};

// FatalError naming the state file if it has no "bodies" attribute.
std::vector<CaseBody> caseBodies(const SampledState& s);

// Index of the body the entry `key` of dict names; FatalError at that entry
// listing the bodies of the case if there is none of that name.
int bodyIndex(const SampledState& s, const Dictionary& dict, const std::string& key);

// Phase keyword (fluid|wall|solid) of dict, default `deflt`; error lists the valid ones.
ParticleKind readPhase(const Dictionary& dict, const std::string& key, ParticleKind deflt);
}
