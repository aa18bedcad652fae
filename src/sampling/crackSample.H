// crackSample: reports, per selected time, the fracture state of the solids
// (fractureSummary.H) and, with a crack sub-dictionary, the crack tips, branch
// count, crack length and tip speed of a mode-I crack (crackTips.H), and
// writes postProcessing/crackSample/<startTime>/crackSample.dat and, with
// crack, crackSample.summary next to it. States without fracture fields
// ('damage', 'brokenSpringMask') give a clear note and are left out; none
// with them: no output file.
//
// system/crackSampleDict:
//   damageThreshold 0;   // a particle counts as damaged when D > damageThreshold (default 0)
//   crack                // optional: the crack-tip analysis, keywords in crackTips.H
//   {
//       body plate;  origin (0.05 0.02 0.002);  direction (1 0 0);  branchAxis (0 1 0);
//       sliceWidth 2;  gap 3;  minParticles 2;  rayleighSpeed 2120;
//   }
//
// crackSample.dat columns: Time solidParticles damaged damagedFraction
// maxDamage meanDamage brokenSprings (-1: no brokenSpringMask field), and with
// crack: branches crackLength tipX tipY tipZ tipSpeed (leading tip; nan where
// there is no tip, or for the speed no tip at the previous state as well).
// crackSample.summary: "key value" lines initiationTime, branchingTime,
// maxTipSpeed, maxTipSpeedTime ("none" where undefined), finalCrackLength,
// rayleighSpeed (if given), states.
// -plot (crack needed) draws postProcessing/crackSample/crackSample.png: tip
// speed against time, with rayleighSpeed as a horizontal line if given.
#pragma once
#include "crackTips.H"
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
    bool plot = false;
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
    bool crackAnalysed = false;        // the dictionary has crack
    CrackTipSettings crackSettings;    // with crack
    CrackHistory crack;                // with crack: one entry per row
    std::string dataFile;              // "" when nothing was written
    std::string summaryFile;           // "" without crack or rows
    std::string pngFile;               // "" without -plot
};

CrackSampleReport runCrackSample(const CrackSampleOptions& options, std::ostream& log);
}
