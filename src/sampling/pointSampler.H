// type point: fields at a fixed point, Shepard-normalised SPH interpolation
// from the particles of a phase (shepardInterpolation.H).
//   p1 { type point; position (x y z); phase fluid; fields (pressure velocity density); h 0.0038; }
// phase default fluid; fields default (pressure velocity density), any state
// field may be named; h default the state's "h" attribute. Columns: the
// fields' components, inRange (1 if a particle of the phase lies within 2h,
// else 0 and the values are NaN) and neighbours (how many do).
#pragma once
#include "sampler.H"
#include "sphCore/particleKind.H"
#include <array>
#include <memory>

namespace sph
{
class PointSampler : public Sampler
{
public:
    PointSampler(const std::string& name, const Dictionary& dict);
    static std::unique_ptr<Sampler> create(const std::string& name, const Dictionary& dict);

    std::vector<std::string> requiredFields() const override;
    void start(const SampledState& initial) override;
    std::vector<std::string> columns() const override;
    std::vector<std::string> description() const override;
    std::vector<double> sample(const SampledState& state) override;

private:
    std::array<double, 3> position_{};
    ParticleKind phase_;
    std::vector<std::string> fields_;
    std::vector<int> components_;
    double h_ = 0;
    bool hGiven_ = false;
};
}
