// One sampler of a dictionary of samplers (probeHistoryDict's `samplers`, or
// controlDict's `functions` that the solver runs in the time loop) with its
// optional reference curve and metric, and what is done with its sampled
// series: the .dat file, the metric and the PNG. probeHistory and the
// solver's functions (solverFunctions.H) share it, so the same entry gives
// the same files either way.
#pragma once
#include "errorMetric.H"
#include "referenceData.H"
#include "sampler.H"
#include "samplerOutput.H"
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace sph
{
struct SamplerSetup
{
    std::unique_ptr<Sampler> sampler;
    bool hasReference = false;
    ReferenceSpec reference;
    Curve referenceCurve;
    bool hasMetric = false;
    MetricSpec metric;
    Dictionary dict;
};

// The samplers of `samplers` (each a sub-dictionary with a type), in order;
// FatalError (located) for a non-dictionary entry, an unknown type, or a bad
// reference or metric.
std::vector<SamplerSetup> readSamplerSetups(const Dictionary& samplers, const std::string& caseDir);

// The fields the samplers need, each once in first-use order: their required
// fields, and with optional also those they read when present
std::vector<std::string> samplerFields(const std::vector<SamplerSetup>& setups, bool optional);

struct SamplerReport
{
    std::string name, type;
    SampledSeries series;
    std::string dataFile;
    bool hasMetric = false;
    std::string metricType, metricFile;
    MetricResult metric;
    std::string pngFile;  // "" without a plot
};

// The report of a sampler before any row: name, type, columns (after
// start()), and the data file it writes.
SamplerReport newSamplerReport(const SamplerSetup& s, const std::string& dataFile);

// After the series is complete: the metric (postProcessing/<name>/<name>.metric)
// when the sampler has one and, with plot, postProcessing/<name>/<name>.png
// drawn from r.dataFile; results logged.
void finishSamplerReport(const SamplerSetup& s, SamplerReport& r, const std::string& caseDir, bool plot,
                         std::ostream& log);
}
