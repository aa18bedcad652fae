// Output of a sampler, OpenFOAM's postProcessing layout:
//   <case>/postProcessing/<name>/<startTime>/<name>.dat
// '#' header lines (sampler name and type, what it samples, the column
// names), then one row per sampled time: time first, values with %.9g.
#pragma once
#include "sampler.H"
#include <string>
#include <vector>

namespace sph
{
struct SampledSeries
{
    std::vector<std::string> columns;  // without time
    std::vector<double> times;
    std::vector<std::vector<double>> rows;
};

// <case>/postProcessing/<name>
std::string samplerOutputDir(const std::string& caseDir, const std::string& name);
// <case>/postProcessing/<name>/<startTimeName>/<name>.dat
std::string samplerDataPath(const std::string& caseDir, const std::string& name, const std::string& startTimeName);

// Creates the folders and writes the file atomically; FatalError naming it on failure.
void writeSamplerData(const std::string& path, const Sampler& sampler, const SampledSeries& series);

// Reads a file writeSamplerData wrote: the columns of its last '#' line
// (after Time) and its rows; FatalError naming the file and line of a row
// with another number of values or a value that is not a number.
SampledSeries readSamplerData(const std::string& path);

// Writes text to path atomically (folders created).
void writeTextFile(const std::string& path, const std::string& text);
}
