// crackSample: reports, per selected time, the fracture state of the solids
// (fractureSummary.H), their fragments (fragments.H), the crack surface
// (crackSurface.H) and, with a crack sub-dictionary, the crack tips, branch
// count, crack length and tip speed of a mode-I crack (crackTips.H), with a
// path sub-dictionary the crack path of the last state and its distance to a
// reference polyline (crackPath.H), and writes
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
//   surface              // optional: facetSpringLength 1.2; (crackSurface.H)
//   {
//   }
//   path                 // optional: the crack path, keywords in crackPath.H
//   {
//       plane xy;
//       reference { file "constant/crackPath.csv"; xColumn x; yColumn y; }
//   }
// Fragments are counted, and the crack surface is built, in every state with
// the fields referencePosition, springSlot, brokenSpringMask and body (the
// solver's fracture states), on the pseudo-spring network rebuilt once from
// the first of them; the surfaces go to
// postProcessing/crackSample/<startTime>/surface/crackSurface_<timeName>.vtp
// with the ParaView series crackSurface.pvd. path needs such a state: the
// last one is projected (crackPath.dat next to crackSample.dat).
//
// crackSample.dat columns: Time solidParticles damaged damagedFraction
// maxDamage meanDamage brokenSprings (-1: no brokenSpringMask field), with
// crack: branches crackLength tipX tipY tipZ tipSpeed (leading tip; nan where
// there is no tip, or for the speed no tip at the previous state as well),
// then fragments debris largestFragment secondFragment (fragments of >=
// minParticles particles, particles in smaller components, the particles of
// the two largest fragments, 0 without one) and crackArea (the crack
// surface's area [m^2], crackSurface.H); the last five -1 where the state
// lacks the fields above.
// crackSample.summary: "key value" lines; with crack initiationTime,
// branchingTime, maxTipSpeed, maxTipSpeedTime ("none" where undefined),
// finalCrackLength, rayleighSpeed (if given); with fragments counted
// minFragmentParticles, detachmentTime (the first state where a body has two
// fragments or more), detachmentBody, detachmentFragments (its fragment
// sizes, largest first, as "(n1 n2 ..)"; the three "none" without
// detachment), finalFragments, then finalCrackArea [m^2] and
// crackSurfaceSeries (the .pvd); with path pathTime, pathPlane, pathPoints
// (crack points) and, with a reference, pathMeanDistance, pathMaxDistance,
// pathReferenceMaxDistance, pathHausdorffDistance [m] ("none" without crack
// points); then states.
// -plot (crack or path needed) draws, with crack,
// postProcessing/crackSample/crackSample.png: tip speed against time, with
// rayleighSpeed as a horizontal line if given; with path crackPath.png next
// to it (crackPath.H).
#pragma once
#include "crackPath.H"
#include "crackSurface.H"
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
    std::optional<double> crackArea;         // [m^2], the same states (crackSurface.H)
    std::string surfaceFile;                 // its .vtp, "" without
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
    CrackSurfaceSettings surfaceSettings;
    std::string surfaceSeriesFile;     // the .pvd, "" without a crack surface
    bool pathAnalysed = false;         // the dictionary has path
    CrackPathSettings pathSettings;    // with path
    std::optional<CrackPath> path;     // with path: of the last state with a crack surface
    std::optional<PathDistances> pathDistances;  // with a reference and crack points
    std::string pathDataFile;          // crackPath.dat, with path
    std::string dataFile;              // "" when nothing was written
    std::string summaryFile;           // "" without rows, or without crack and fragments
    std::string pngFile;               // tip speed: "" without -plot or crack
    std::string pathPngFile;           // crackPath.png: "" without -plot or path
};

CrackSampleReport runCrackSample(const CrackSampleOptions& options, std::ostream& log);
}
