// Time directories of a case, OpenFOAM layout: <case>/0, <case>/0.05,
// <case>/1e-05 ... each holding the particle state file particles.h5
// (stateFile.H). Other folders (constant, system, postProcessing) and time
// folders without a complete particles.h5 (e.g. only a leftover .tmp of a
// killed run) are not times.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace sph
{
inline constexpr const char* stateFileName = "particles.h5";

// OpenFOAM's general time format: like printf("%.<precision>g"), trailing
// zeros dropped, "0" for zero (also -0). 0.05 -> "0.05", 1e-5 -> "1e-05",
// 1.5 -> "1.5", 100 -> "100". FatalError for non-finite t or precision
// outside 1..17.
std::string timeName(double t, int precision = 6);

// <caseDir>/<timeName>/particles.h5
std::string stateFilePath(const std::string& caseDir, const std::string& timeName);

// (time value, folder name) of every time folder holding particles.h5,
// sorted by time. FatalError if caseDir is not a directory.
std::vector<std::pair<double, std::string>> listTimes(const std::string& caseDir);

// The last entry of listTimes; FatalError naming caseDir if there is none.
std::pair<double, std::string> latestTime(const std::string& caseDir);

}
