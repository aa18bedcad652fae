// crackSample: reports, per selected time, the fracture state of the solids
// (fractureSummary.H), their fragments (fragments.H) and, with a crack
// sub-dictionary, the crack tips, branch count, crack length and tip speed of
// a mode-I crack (crackTips.H), and writes
// postProcessing/crackSample/<startTime>/crackSample.dat and, with crack or
// fragments, crackSample.summary next to it. States without fracture fields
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
//   fragments            // optional: minParticles 2; body plate; (fragments.H)
//   {
//       minParticles 2;
//   }
// Fragments are counted in every state with the fields referencePosition,
// springSlot, brokenSpringMask and body (the solver's fracture states), on
// the pseudo-spring network rebuilt once from the first of them.
//
// crackSample.dat columns: Time solidParticles damaged damagedFraction
// maxDamage meanDamage brokenSprings (-1: no brokenSpringMask field), with
// crack: branches crackLength tipX tipY tipZ tipSpeed (leading tip; nan where
// there is no tip, or for the speed no tip at the previous state as well),
// then fragments debris largestFragment secondFragment (fragments of >=
// minParticles particles, particles in smaller components, the particles of
// the two largest fragments, 0 without one; all -1 where the state lacks the
// fields above).
// crackSample.summary: "key value" lines; with crack initiationTime,
// branchingTime, maxTipSpeed, maxTipSpeedTime ("none" where undefined),
// finalCrackLength, rayleighSpeed (if given); with fragments counted
// minFragmentParticles, detachmentTime (the first state where a body has two
// fragments or more), detachmentBody, detachmentFragments (its fragment
// sizes, largest first, as "(n1 n2 ..)"; the three "none" without
// detachment), finalFragments; then states.
// -plot (crack needed) draws postProcessing/crackSample/crackSample.png: tip
// speed against time, with rayleighSpeed as a horizontal line if given.
#pragma once
#include "crackTips.H"
#include "fractureSummary.H"
#include "fragments.H"
#include "timeSelection.H"
#include <optional>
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
    std::optional<FragmentState> fragments;  // states with the fields of fragments.H
};

struct FragmentDetachment
{
    double time = 0;
    std::string timeName;
    BodyFragments body;  // the first body with two fragments or more
};

struct CrackSampleReport
{
    std::vector<CrackSampleRow> rows;  // empty when no state has fracture fields
    bool crackAnalysed = false;        // the dictionary has crack
    CrackTipSettings crackSettings;    // with crack
    CrackHistory crack;                // with crack: one entry per row
    FragmentSettings fragmentSettings;
    bool fragmentsCounted = false;     // a row has fragments
    double springRadius = 0;           // [m] of the rebuilt network, with fragments counted
    std::optional<FragmentDetachment> detachment;
    std::string dataFile;              // "" when nothing was written
    std::string summaryFile;           // "" without rows, or without crack and fragments
    std::string pngFile;               // "" without -plot
};

CrackSampleReport runCrackSample(const CrackSampleOptions& options, std::ostream& log);
}
