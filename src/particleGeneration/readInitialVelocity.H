// The initialVelocity sub-dictionary of a solid block in
// system/blockParticlesDict; `type` selects a registered model (initialVelocity.H):
//   initialVelocity { type uniform; value (0 0 0.1); }
//   initialVelocity { type cantileverBendingMode;
//                     clampedEnd  0;       // root position along axis [m]
//                     axis        x;       // along the length: x|y|z
//                     direction   z;       // velocity component: x|y|z, not axis
//                     length      0.2;     // free length [m], > 0
//                     tipVelocity 0.57;    // velocity at the free end [m/s]
//                     kL          1.8751040687; }   // optional, > 0 (default: first mode)
// Keywords are checked; an unknown type lists the valid ones; errors at file:line.
// A new model is one reader function and one line in initialVelocityTypes().
#pragma once
#include "initialVelocity.H"
#include "dictionary/dictionary.H"
#include <map>
#include <string>
#include <vector>

namespace sph
{
using InitialVelocityReader = InitialVelocity (*)(const Dictionary& dict);

// type name -> reader
const std::map<std::string, InitialVelocityReader>& initialVelocityTypes();
std::vector<std::string> initialVelocityTypeNames();

InitialVelocity readInitialVelocity(const Dictionary& dict);
}
