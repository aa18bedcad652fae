#include "samplerRegistry.H"
#include "bodySampler.H"
#include "forceSampler.H"
#include "frontSampler.H"
#include "heightSampler.H"
#include "particleSampler.H"
#include "pointSampler.H"

namespace sph
{
const std::map<std::string, SamplerFactory>& samplerTypes()
{
    static const std::map<std::string, SamplerFactory> types = {
        {"body", &BodySampler::create},
        {"force", &ForceSampler::create},
        {"front", &FrontSampler::create},
        {"height", &HeightSampler::create},
        {"particle", &ParticleSampler::create},
        {"point", &PointSampler::create},
    };
    return types;
}

std::vector<std::string> samplerTypeNames()
{
    std::vector<std::string> names;
    for (const auto& t : samplerTypes()) names.push_back(t.first);
    return names;
}

std::unique_ptr<Sampler> newSampler(const std::string& name, const Dictionary& dict)
{
    const std::string type = dict.getChoice("type", samplerTypeNames());
    return samplerTypes().at(type)(name, dict);
}
}
