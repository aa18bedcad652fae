// type height: the free-surface height of a phase on a vertical line, robust
// to spray and detached droplets by the rule of frontPosition.H.
//   height { type height; position (0.3 0.05); axis z; radius 0.02; minNeighbours 4; }
// axis x|y|z (default z): the vertical axis, along which the height is
// measured. position: the line, as its two coordinates across the axis in
// x, y, z order ((x y) for axis z, (x z) for axis y, (y z) for axis x), or as
// a point (x y z) on it whose axis component is ignored. phase fluid|wall|solid
// (default fluid). radius (default 2 dp, dp from the state's "dp" attribute),
// minNeighbours (default 4).
//
// Rule: the column is the particles of the phase whose distance across the
// axis to the line is < radius. Its top particle is the column particle of
// largest axis coordinate that has at least minNeighbours OTHER particles of
// the phase (in the column or not) within a distance <= radius: the front rule
// of frontPosition.H, so a droplet or spray of at most minNeighbours particles
// farther than radius from the bulk never sets the height. The height is the
// top of that particle's cell: its coordinate + dp/2 (a layer of n particle
// rows from z0 - dp/2 has height z0 - dp/2 + n dp).
// Columns: height (NaN when no column particle qualifies, e.g. no fluid
// within radius of the line), wet (1 if one qualifies, else 0) and above
// (column particles above the top particle, ignored as detached).
//
// Cost: per sample, the particles of the phase within 2 radius of the line are
// gathered (O(N)); column particles are tried from the highest down, each
// counting its neighbours among those, until one qualifies.
#pragma once
#include "sampler.H"
#include "sphCore/particleKind.H"
#include <array>
#include <memory>

namespace sph
{
class HeightSampler : public Sampler
{
public:
    HeightSampler(const std::string& name, const Dictionary& dict);
    static std::unique_ptr<Sampler> create(const std::string& name, const Dictionary& dict);

    std::vector<std::string> requiredFields() const override;
    void start(const SampledState& initial) override;
    std::vector<std::string> columns() const override;
    std::vector<std::string> description() const override;
    std::vector<double> sample(const SampledState& state) override;

private:
    int axis_ = 2;
    std::array<double, 2> line_{};  // the line's coordinates across the axis, in x, y, z order
    ParticleKind phase_;
    double radius_ = 0;
    int minNeighbours_ = 4;
    bool radiusGiven_ = false;
    double dp_ = 0;
};
}
