// type particle: a material point followed through the run.
//   tip { type particle; body gate; position (x y z); fields (displacement velocity stress); }
// At start() the particle nearest to `position` among the particles of `body`
// (or, without body, of the bodies whose box contains the point) is chosen in
// the case's initial state and then followed by its 'id' field, so sorting and
// restarts do not matter. The point must lie inside the body's bounding box
// grown by dp (the state's "dp" attribute, 0 if absent): otherwise it is an
// error naming the bodies and their boxes ("outside every body").
// Columns: position, displacement (position - initial position), velocity,
// pressure, density, then every further field of `fields` (any state field).
#pragma once
#include "sampler.H"
#include <array>
#include <cstdint>
#include <memory>

namespace sph
{
class ParticleSampler : public Sampler
{
public:
    ParticleSampler(const std::string& name, const Dictionary& dict);
    static std::unique_ptr<Sampler> create(const std::string& name, const Dictionary& dict);

    std::vector<std::string> requiredFields() const override;
    void start(const SampledState& initial) override;
    std::vector<std::string> columns() const override;
    std::vector<std::string> description() const override;
    std::vector<double> sample(const SampledState& state) override;

    std::int64_t particleId() const { return id_; }

private:
    Dictionary dict_;  // for located errors at start()
    std::array<double, 3> requested_{};
    std::vector<std::string> extraFields_;
    std::vector<int> extraComponents_;
    std::string bodyName_;
    std::int64_t id_ = -1;
    std::array<double, 3> initial_{};
    double distance_ = 0, initialTime_ = 0;
};
}
