// type body: integral quantities of one body.
//   gate { type body; body gate; }
// Columns: centre of mass (mass-weighted), bounding box min and max of the
// particle positions, kinetic energy 0.5 sum m |v|^2, total mass.
#pragma once
#include "sampler.H"
#include <memory>

namespace sph
{
class BodySampler : public Sampler
{
public:
    BodySampler(const std::string& name, const Dictionary& dict);
    static std::unique_ptr<Sampler> create(const std::string& name, const Dictionary& dict);

    std::vector<std::string> requiredFields() const override;
    void start(const SampledState& initial) override;
    std::vector<std::string> columns() const override;
    std::vector<std::string> description() const override;
    std::vector<double> sample(const SampledState& state) override;

private:
    Dictionary dict_;
    std::string bodyName_;
    int body_ = -1;
};
}
