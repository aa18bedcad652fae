// type front: the extreme coordinate of a phase along an axis, ignoring
// detached droplets by the rule of frontPosition.H.
//   front { type front; phase fluid; axis x; side max; minNeighbours 4; radius 0.0058; }
// phase fluid|wall|solid (default fluid), axis x|y|z (default x), side max|min
// (default max), minNeighbours (default 4), radius (default 2 dp, dp from the
// state's "dp" attribute). Columns: <axis> (NaN if no particle qualifies) and
// beyond (particles of the phase beyond the front).
#pragma once
#include "frontPosition.H"
#include "sampler.H"
#include "sphCore/particleKind.H"
#include <memory>

namespace sph
{
class FrontSampler : public Sampler
{
public:
    FrontSampler(const std::string& name, const Dictionary& dict);
    static std::unique_ptr<Sampler> create(const std::string& name, const Dictionary& dict);

    std::vector<std::string> requiredFields() const override;
    void start(const SampledState& initial) override;
    std::vector<std::string> columns() const override;
    std::vector<std::string> description() const override;
    std::vector<double> sample(const SampledState& state) override;

private:
    ParticleKind phase_;
    FrontRule rule_;
    bool radiusGiven_ = false;
};
}
