// type force: the force of the water on a solid body, or on a zone of it.
//   gateForce { type force; body gate; }
//   tipForce  { type force; body gate; zone { min (0.28 0 0); max (0.3 0.1 0.08); } }
// body: a solid body (bodyKinds of the case). zone (optional): a box, min and
// max corners [m], in the REFERENCE configuration: a particle is in it when
// its "referencePosition" (the solid solver writes it) lies in [min, max]
// component-wise, or its "position" in states without referencePosition.
// The selection is made anew in every state (particles are re-sorted between
// states).
// Columns: fluidForce_x fluidForce_y fluidForce_z, the sum over the selected
// particles of the field "fluidForce" (real x3, the force of the water on each
// structure particle, eq. (24), in N), and particles, their count.
// The case's initial state (its earliest time: blockParticles' state, before
// the solver computed any force) gives NaN forces when it has no fluidForce.
// FatalError when any other sampled state has no fluidForce field (the solver
// writes it only in scenes with water and a solid), when the body is not a
// solid body, and when the zone (or the body) selects no particle.
#pragma once
#include "sampler.H"
#include <array>
#include <memory>

namespace sph
{
class ForceSampler : public Sampler
{
public:
    ForceSampler(const std::string& name, const Dictionary& dict);
    static std::unique_ptr<Sampler> create(const std::string& name, const Dictionary& dict);

    std::vector<std::string> requiredFields() const override;
    std::vector<std::string> optionalFields() const override;
    void start(const SampledState& initial) override;
    std::vector<std::string> columns() const override;
    std::vector<std::string> description() const override;
    std::vector<double> sample(const SampledState& state) override;

private:
    bool inZone(const FieldArray& x, std::size_t i) const;

    Dictionary dict_;
    std::string bodyName_;
    int body_ = -1;
    std::string initialTime_;  // the time folder of the case's initial state
    bool zone_ = false;
    std::array<double, 3> min_{}, max_{};
};
}
