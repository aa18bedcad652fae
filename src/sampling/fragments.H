// Fragments of the solids in one written state: the connected components of
// the intact pseudo-springs (paper section 3.3), per solid body.
//
// The network is the solver's (fracture/pseudoSpringNetwork.H), rebuilt once
// on the host from the first analysed state: over the spring slots (field
// "springSlot", int32, -1: no springs), from the reference positions
// ("referencePosition", real x3) and the bodies ("body"), with the spring
// radius springRadius * dp. Slots the first state lacks (particles that left
// the domain) join no spring, as in the solver's rebuild after a restart.
// Bit k of a particle's "brokenSpringMask" (int32) marks the k-th spring of
// its CSR range broken; fracture/breakSprings.H breaks both ends of a spring
// in the same step, and a spring counts as intact only when neither end marks
// it broken and both ends are in the state. Union-find over the intact
// springs: O(springs) per state.
//
// A component of >= minParticles particles is a fragment; the particles of
// smaller components are debris (with the default minParticles 2: the
// isolated particles, all of whose springs are broken).
//
// system/crackSampleDict (optional):
//   fragments
//   {
//       minParticles 2;   // particles of a fragment (>= 1; default 2)
//       body plate;       // a solid body (default: every solid body of the case)
//       detachmentReference 0.185;  // [s] optional: the summary's detachmentError,
//                         // detachmentTime - reference (none without a detachment)
//   }
// The spring radius is solid { springRadius ..; } of <case>/system/sphSchemes
// (its #includeEtc defaults included), 1.8 (defaultSpringRadiusFactor) where
// the case has no such file or entry; dp is the state's "dp" attribute, else
// dp of <case>/system/blockParticlesDict.
#pragma once
#include "fracture/pseudoSpringNetwork.H"
#include "stateFieldAccess.H"
#include "dictionary/dictionary.H"
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sph
{
struct FragmentSettings
{
    long minParticles = 2;
    std::string bodyName;  // "": every solid body
    double detachmentReference = 0;  // [s] a reference detachment time for detachmentError; 0 = none
    Dictionary dict;       // the fragments sub-dictionary (empty without one), for located errors
};

// The particle index of each of `slots` spring slots in `state` (-1 where
// absent); FatalError naming the state for a slot out of range or held
// twice (source: what the network was built from, for the message).
std::vector<std::int64_t> particleOfSlot(const SampledState& state, std::size_t slots, const std::string& source);

// Keywords checked; minParticles must be >= 1, detachmentReference > 0.
FragmentSettings readFragmentSettings(const Dictionary& fragments);

struct BodyFragments
{
    int body = -1;
    std::string name;
    std::vector<std::size_t> sizes;  // particles of each fragment, largest first
    std::size_t debris = 0;          // particles in components of fewer than minParticles
};

struct FragmentState
{
    std::vector<BodyFragments> bodies;  // the analysed solid bodies, by body index

    std::size_t fragments() const;
    std::size_t debris() const;
    std::size_t largest() const;  // particles of the largest fragment of all bodies, 0 without one
    std::size_t second() const;   // the second largest, 0 without one
    // the first body with two fragments or more; nullptr if none
    const BodyFragments* detachedBody() const;
};

// The state has referencePosition, springSlot, brokenSpringMask and body.
bool hasFragmentFields(const ParticleFields& fields);

// springRadius (sphSchemes, default 1.8) * dp of the case of `state`
double caseSpringRadius(const SampledState& state, const std::string& caseDir);

// the periods of the periodic axes of the case's domain (system/blockParticlesDict,
// domain/periodic) as the solver's neighbour grid takes them; none without
// that file or axes
MinimumImage caseMinimumImage(const std::string& caseDir);

class FragmentAnalysis
{
public:
    // network of `first` with springs of length <= springRadius [m], across
    // the periodic faces of image as the solver's
    FragmentAnalysis(const SampledState& first, const FragmentSettings& settings, double springRadius,
                     const MinimumImage& image = {});

    const PseudoSpringNetwork& network() const { return net_; }
    const MinimumImage& image() const { return image_; }
    FragmentState analyse(const SampledState& state) const;

private:
    PseudoSpringNetwork net_;
    MinimumImage image_;
    std::string source_;                    // the state the network was built from
    std::vector<std::int32_t> bodyOfSlot_;  // -1: slot absent from the first state
    std::vector<BodyFragments> bodies_;     // the analysed bodies, no fragments yet
    std::vector<int> analysedIndex_;        // body index -> position in bodies_, -1: not analysed
    std::size_t minParticles_ = 2;
};
}
