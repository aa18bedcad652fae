// One written state as the samplers see it, and type-independent access to its
// fields (states hold float or double reals, int8/32/64 integers).
#pragma once
#include "caseIO/stateFile.H"
#include "sphCore/particleFields.H"
#include <cstddef>
#include <string>
#include <vector>

namespace sph
{
struct SampledState
{
    double time = 0;
    std::string timeName;  // the time folder's name
    std::string path;      // <case>/<timeName>/particles.h5, or what the solver's current state is
    std::string caseDir;   // the case directory (for its constant/ dictionaries)
    ParticleFields fields;
    StateMetadata meta;
};

// Reads <caseDir>/<timeName>/particles.h5; FatalError naming the file and any
// field of `required` it lacks.
SampledState readSampledState(const std::string& caseDir, double time, const std::string& timeName,
                              const std::vector<std::string>& required);

// The field `name` of the state; FatalError naming the field, the state file
// and the fields it has.
const FieldArray& stateField(const SampledState& s, const std::string& name);
// the same, and FatalError "Field changed shape" unless it has `components`
// (the count the initial state had)
const FieldArray& stateField(const SampledState& s, const std::string& name, int components);

// Component k of a field (any type), converted to double.
std::vector<double> componentAsDouble(const FieldArray& f, int k);

// Value of component k of particle i (any type) as double.
double valueAsDouble(const FieldArray& f, int k, std::size_t i);

// A numeric string attribute of the state (e.g. "dp", "h"); FatalError naming
// the attribute and the file if it is absent or not a number.
double numericAttribute(const SampledState& s, const std::string& name);
}
