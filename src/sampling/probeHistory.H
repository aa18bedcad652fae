// probeHistory: samples the written states of a case with the samplers of
// system/probeHistoryDict, writes postProcessing/<name>/<startTime>/<name>.dat,
// and for a sampler with a metric computes it (postProcessing/<name>/<name>.metric:
// against the sampler's reference curve, or for a scalar metric such as
// oscillationPeriod against the value in metric{}) and, with -plot, draws
// postProcessing/<name>/<name>.png (sampled columns against time, or the
// sampled curve over the reference on the reference's axes).
//
// system/probeHistoryDict:
//   samplers
//   {
//       front { type front; phase fluid; axis x;
//               reference { file "constant/validation/x.csv"; xColumn T; yColumn Z;
//                           xScale #eval{ sqrt(2*9.81/0.05715) }; yScale #eval{ 1/0.05715 }; }
//               metric { type arrivalTimeRms; minY 1.2; } }
//       tip   { type particle; body gate; position (0.29 0.05 0.079); fields (displacement velocity); }
//       plate { type particle; body plate; position (0.2 0.01 0.01);
//               metric { type oscillationPeriod; column displacement_z; period 0.276874; } }
//       gate  { type body; body gate; }
//       push  { type force; body gate; zone { min (0.28 0 0); max (0.3 0.1 0.08); } }
//       p1    { type point; position (0.4 0.05 0.01); }
//       h1    { type height; position (0.3 0.05); axis z; }
//   }
// The sampler types are those of samplerRegistry.H; the reference and metric
// sub-dictionaries those of referenceData.H and errorMetric.H.
//
// -functions: instead of sampling written states with probeHistoryDict, the
// series the solver sampled in the time loop with controlDict's functions
// (solverFunctions.H): postProcessing/<name>/<startTime>/<name>.dat of
// every start time (restarts), concatenated in time order (a later start
// time replaces the rows of earlier ones from its start on) into
// postProcessing/<name>/<name>.all.dat, then the metrics and plots of those
// entries, drawn from it. -time does not apply.
#pragma once
#include "samplerSetup.H"
#include "timeSelection.H"
#include <ostream>
#include <string>
#include <vector>

namespace sph
{
inline constexpr const char* probeHistoryDictName = "system/probeHistoryDict";

struct ProbeHistoryOptions
{
    std::string caseDir = ".";
    TimeSelection times;  // default: all
    bool plot = false;
    bool functions = false;  // -functions: the series of controlDict's functions (solverFunctions.H)
};

// Runs the whole tool; progress and results go to log. FatalError for a
// missing case, dictionary, field, body, reference ... (located).
std::vector<SamplerReport> runProbeHistory(const ProbeHistoryOptions& options, std::ostream& log);
}
