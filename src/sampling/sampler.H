// A sampler of probeHistory: one named entry of system/probeHistoryDict's
// `samplers`, selected by its `type` (samplerRegistry.H). It turns each
// selected state into one row of numbers (the columns after time).
//
// Life cycle: construct from its dictionary (keywords checked), start() once
// with the case's initial state (its earliest time folder, whatever -time
// selects), then sample() each selected state in time order. columns() and
// description() are valid after start().
#pragma once
#include "stateFieldAccess.H"
#include "dictionary/dictionary.H"
#include <string>
#include <vector>

namespace sph
{
class Sampler
{
public:
    Sampler(std::string name, std::string type) : name_(std::move(name)), type_(std::move(type)) {}
    virtual ~Sampler() = default;
    Sampler(const Sampler&) = delete;
    Sampler& operator=(const Sampler&) = delete;

    const std::string& name() const { return name_; }
    const std::string& type() const { return type_; }

    // fields every sampled state must have
    virtual std::vector<std::string> requiredFields() const = 0;
    // fields it reads when the state has them (the in-loop samplers get the
    // required and these from the device, no others)
    virtual std::vector<std::string> optionalFields() const { return {}; }
    virtual void start(const SampledState& initial) = 0;
    virtual std::vector<std::string> columns() const = 0;
    // lines for the '#' header of the output (what is sampled, the rule used)
    virtual std::vector<std::string> description() const = 0;
    virtual std::vector<double> sample(const SampledState& state) = 0;

private:
    std::string name_, type_;
};

// keywords every sampler dictionary may have besides its own
std::vector<std::string> samplerKeywords(std::vector<std::string> own);

// "name_x name_y name_z" for 3 components, "name_0 .." for others, "name" for 1
std::vector<std::string> componentColumns(const std::string& name, int components);

// "(x y z)" with %g
std::string pointText(const std::array<double, 3>& p);
}
