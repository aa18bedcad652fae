// The solver's in-loop sampling, OpenFOAM's function objects: the entries of
// system/controlDict's `functions` are samplers, the same entries (same
// types, keywords, reference and metric) as probeHistoryDict's `samplers`,
// and each samples the solver's state every executeInterval steps, because
// written states are too sparse for a time history:
//
//   functions
//   {
//       front { type front; phase fluid; axis x; executeInterval 10;   // steps (default 1)
//               reference { ... } metric { ... } }
//   }
//
// Each function samples the run's first state and then every state whose
// step index is a multiple of its executeInterval (absolute indices, so a
// restarted run samples the same steps), plus the last state of the run.
// A sampler starts (picks its material point, body, ...) from the case's
// first time folder, as probeHistory's do, so in-loop and post-processed
// samples of the same state are the same numbers. Output:
// postProcessing/<name>/<startTime>/<name>.dat (startTime: the time the
// run started from), rewritten atomically at every written time and at the
// end, so a run that stops keeps its history up to its last written state;
// a restarted run writes a new start-time folder. `probeHistory -functions`
// concatenates the folders in time order, computes the metrics and plots.
//
// Sampling downloads from the device only the fields the functions read
// (sampledFields(): each sampler's required and optional fields), the only
// host<->device traffic of the time loop besides small reductions and
// writes; executeInterval sets how often it is paid.
#pragma once
#include "samplerSetup.H"
#include "stateFieldAccess.H"
#include <string>
#include <vector>

namespace sph
{
inline constexpr const char* functionsKeyword = "functions";

class SolverFunctions
{
public:
    // The functions of <caseDir>/system/controlDict (none without a
    // `functions` entry); FatalError (located) for bad entries.
    explicit SolverFunctions(const std::string& caseDir);

    bool empty() const { return functions_.empty(); }
    // fields every function needs in the sampled states
    const std::vector<std::string>& requiredFields() const { return requiredFields_; }
    // the fields any function reads (required or optional): all a sampled state needs
    const std::vector<std::string>& sampledFields() const { return sampledFields_; }
    // does any function sample the state after step `index`?
    bool due(long index) const;

    // Starts every sampler from the case's first time folder and samples
    // `current`, the state the run starts from (time folder startTimeName).
    void start(const SampledState& current, const std::string& startTimeName);
    // the functions due at step `index` sample the state (last: all of them,
    // once, unless they sampled this time already)
    void sample(const SampledState& state, long index, bool last = false);
    // (re)writes every function's .dat file
    void write() const;

    // the data file of each function, in order
    std::vector<std::string> dataFiles() const;

private:
    struct Function
    {
        SamplerSetup setup;
        long interval = 1;
        SamplerReport report;
    };
    void sampleOne(Function& f, const SampledState& state);

    std::string caseDir_;
    std::vector<Function> functions_;
    std::vector<std::string> requiredFields_, sampledFields_;
};

// The samplers of controlDict's functions with their executeInterval
// checked (>= 1), without starting them (probeHistory -functions).
std::vector<SamplerSetup> readFunctionSetups(const std::string& caseDir);
}
