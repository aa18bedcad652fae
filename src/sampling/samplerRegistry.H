// The sampler types probeHistory knows, by the `type` keyword of a sampler
// dictionary. A new sampler is one class with a static create() and one line
// in samplerRegistry.cpp.
#pragma once
#include "sampler.H"
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sph
{
using SamplerFactory = std::unique_ptr<Sampler> (*)(const std::string& name, const Dictionary& dict);

// type name -> factory
const std::map<std::string, SamplerFactory>& samplerTypes();
std::vector<std::string> samplerTypeNames();

// The sampler `name` described by dict; an unknown or missing type is a
// FatalError at the entry that lists the valid types.
std::unique_ptr<Sampler> newSampler(const std::string& name, const Dictionary& dict);
}
