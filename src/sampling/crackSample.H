// crackSample: reports, per selected time, the fracture state of the solids
// (fractureSummary.H) and writes postProcessing/crackSample/<startTime>/crackSample.dat.
// States without fracture fields (the solver does not write them yet) give a
// clear note and no output file.
//
// system/crackSampleDict:
//   damageThreshold 0;   // a particle counts as damaged when D > damageThreshold (default 0)
#pragma once
#include "fractureSummary.H"
#include "timeSelection.H"
#include <ostream>
#include <string>
#include <vector>

namespace sph
{
inline constexpr const char* crackSampleDictName = "system/crackSampleDict";

struct CrackSampleOptions
{
    std::string caseDir = ".";
    TimeSelection times;
};

struct CrackSampleRow
{
    double time = 0;
    std::string timeName;
    FractureSummary summary;
};

struct CrackSampleReport
{
    std::vector<CrackSampleRow> rows;  // empty when no state has fracture fields
    std::string dataFile;              // "" when nothing was written
};

CrackSampleReport runCrackSample(const CrackSampleOptions& options, std::ostream& log);
}
