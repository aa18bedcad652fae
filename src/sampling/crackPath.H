// Crack path: the crack surface (crackSurface.H) of the last analysed state
// projected on a coordinate plane, drawn with gnuplot and compared with a
// reference polyline.
//
// Projection. plane xy keeps (x, y), xz (x, z), yz (y, z) of a point: the
// first is the plot's horizontal axis. Crack points: the facet centres (the
// broken nearest-neighbour springs' midpoints), one per facet, so a crack
// through the thickness of a plate gives each point once per particle layer.
// The crack region: the union of the facets' projections (convex quadrangles,
// or segments for facets normal to the plane).
//
// Distances to a reference polyline R (its rows in file order, vertices
// joined by segments; a branched path is written as one polyline that runs
// back along a branch, e.g. tip1, junction, tip2, junction, start):
//   pathMeanDistance          mean over the crack points p of d(p, R)
//   pathMaxDistance           max over the crack points of d(p, R)
//   pathReferenceMaxDistance  max over reference samples r of the distance
//                             from r to the crack region (0 inside a facet's
//                             projection); the samples are R's vertices and
//                             points spaced at most dp/2 along each segment,
//                             so a reference branch the crack lacks counts
//   pathHausdorffDistance     max(pathMaxDistance, pathReferenceMaxDistance):
//                             the symmetric Hausdorff distance between the
//                             crack points and the sampled reference
// all in metres in the plane. A crack along the reference line on the lattice
// gives 0 for all four: the facet centres lie on the line and the facets
// cover it without gaps; the reference's sampling misses a crack gap of less
// than dp/2. A reference moved by a distance a normal to a straight crack
// (and no longer than the crack) gives a for all four.
//
// system/crackSampleDict (optional):
//   path
//   {
//       plane xy;                             // xy, xz or yz
//       reference                             // optional
//       {
//           file    "constant/crackPath.csv"; // CSV as in referenceData.H ($FOAM_CASE, relative to the case)
//           xColumn x;  yColumn y;            // its columns of the plane's two coordinates
//           xScale 1;   yScale 1;             // optional: column * scale -> metres (e.g. 0.001 for mm)
//           title   "expected path";          // legend (default: the file name)
//           select  { branch main; }          // optional: rows whose cell in 'branch' is 'main'
//       }
//   }
// crackSample writes postProcessing/crackSample/<startTime>/crackPath.dat
// (the crack points: the plane's two coordinates and firstBrokenTime) and,
// with a reference, the distances in crackSample.summary; with -plot,
// postProcessing/crackSample/crackPath.png: the crack points coloured by
// firstBrokenTime (gnuplot palette), the bounding box of each solid body's
// reference positions widened by dp/2 (the particles' cells), and the
// reference polyline.
#pragma once
#include "crackSurface.H"
#include "dictionary/dictionary.H"
#include "referenceData.H"
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace sph
{
using Point2 = std::array<double, 2>;

struct CrackPathSettings
{
    std::string plane = "xy";
    std::array<int, 2> axes{0, 1};  // the coordinates kept
    bool hasReference = false;
    ReferenceSpec reference;        // with hasReference
    Dictionary dict;                // the path sub-dictionary, for located errors
};

// The path sub-dictionary (keywords checked, plane one of xy, xz, yz).
CrackPathSettings readCrackPathSettings(const Dictionary& path, const std::string& caseDir);

// The reference polyline in metres (readReferenceCsv's errors: file, line, column).
Curve readCrackPathReference(const CrackPathSettings& settings);

struct CrackPath
{
    double time = 0;
    std::string timeName;
    std::array<int, 2> axes{0, 1};
    double dp = 0;
    std::vector<Point2> points;                    // facet centres, projected
    std::vector<double> firstBrokenTime;           // per point
    std::vector<std::array<Point2, 4>> regions;    // facet corners, projected
};

CrackPath projectCrackPath(const CrackSurface& surface, const std::array<int, 2>& axes);

struct PathDistances
{
    double mean = 0, max = 0, referenceMax = 0, hausdorff = 0;
    std::size_t referenceSamples = 0;
};

// Distance from p to the polyline (a single vertex: to that point).
double polylineDistance(const Point2& p, const Curve& polyline);

// The distances above; nullopt when the path has no point (no crack) or the
// reference no vertex.
std::optional<PathDistances> comparePath(const CrackPath& path, const Curve& reference);

struct BodyOutline
{
    std::string name;
    Point2 lo{0, 0}, hi{0, 0};
};

// Per solid body with spring slots: the bounding box of its particles'
// reference positions in the plane, widened by dp/2.
std::vector<BodyOutline> bodyOutlines(const SampledState& state, const std::array<int, 2>& axes, double dp);

// crackPath.dat: '#' header naming the plane's axes, then "a b firstBrokenTime" per point.
void writeCrackPathData(const std::string& file, const CrackPath& path);

// Draws png from dataFile (writeCrackPathData's) with the outlines and, if
// given, the reference; the gnuplot script and data files next to png.
// FatalError if gnuplot is missing or fails.
void plotCrackPath(const std::string& png, const std::string& dataFile, const CrackPath& path,
                   const std::vector<BodyOutline>& outlines, const Curve* reference, const std::string& referenceTitle);
}
