#include "crackPath.H"
#include "caseBodies.H"
#include "gnuplotPlot.H"
#include "samplerOutput.H"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace sph
{
namespace
{
const char* const axisNames[3] = {"x", "y", "z"};

std::string number(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

double distance(const Point2& a, const Point2& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

double segmentDistance(const Point2& p, const Point2& a, const Point2& b)
{
    const double ex = b[0] - a[0], ey = b[1] - a[1];
    const double l2 = ex * ex + ey * ey;
    double t = l2 > 0 ? ((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / l2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    return distance(p, {a[0] + t * ex, a[1] + t * ey});
}

double crossZ(const Point2& a, const Point2& b, const Point2& p)
{
    return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
}

// distance from p to a convex quadrangle (0 inside); a degenerate one (a
// facet normal to the plane) is its edges
double regionDistance(const Point2& p, const std::array<Point2, 4>& q, double tinyArea)
{
    double area = 0, d = std::numeric_limits<double>::infinity();
    bool pos = true, neg = true;
    for (int k = 0; k < 4; ++k)
    {
        const Point2& a = q[std::size_t(k)];
        const Point2& b = q[std::size_t((k + 1) % 4)];
        area += a[0] * b[1] - b[0] * a[1];
        const double c = crossZ(a, b, p);
        pos = pos && c >= 0;
        neg = neg && c <= 0;
        d = std::min(d, segmentDistance(p, a, b));
    }
    if (std::abs(0.5 * area) > tinyArea && (pos || neg)) return 0;
    return d;
}
}

CrackPathSettings readCrackPathSettings(const Dictionary& d, const std::string& caseDir)
{
    d.checkKeywords({"plane", "reference"});
    CrackPathSettings s;
    s.dict = d;
    s.plane = d.getChoice("plane", {"xy", "xz", "yz"});
    s.axes = s.plane == "xy" ? std::array<int, 2>{0, 1} : s.plane == "xz" ? std::array<int, 2>{0, 2}
                                                                          : std::array<int, 2>{1, 2};
    if (d.found("reference"))
    {
        const Dictionary& r = d.subDict("reference");
        r.checkKeywords({"file", "xColumn", "yColumn", "xScale", "yScale", "title", "select"});
        s.reference = readReferenceSpec(r, caseDir);
        s.hasReference = true;
    }
    return s;
}

Curve readCrackPathReference(const CrackPathSettings& s)
{
    const ReferenceSpec& r = s.reference;
    Curve c = readReferenceCsv(r.file, r.xColumn, r.yColumn, r.where, r.select);
    for (double& x : c.x) x *= r.xScale;
    for (double& y : c.y) y *= r.yScale;
    return c;
}

CrackPath projectCrackPath(const CrackSurface& surface, const std::array<int, 2>& axes)
{
    CrackPath p;
    p.time = surface.time;
    p.timeName = surface.timeName;
    p.axes = axes;
    p.dp = surface.side;
    auto project = [&](const std::array<double, 3>& x) { return Point2{x[std::size_t(axes[0])], x[std::size_t(axes[1])]}; };
    for (const CrackFacet& f : surface.facets)
    {
        p.points.push_back(project(f.centre));
        p.firstBrokenTime.push_back(f.firstBrokenTime);
        std::array<Point2, 4> q;
        for (std::size_t c = 0; c < 4; ++c) q[c] = project(f.corners[c]);
        p.regions.push_back(q);
    }
    return p;
}

double polylineDistance(const Point2& p, const Curve& r)
{
    if (r.x.size() == 1) return distance(p, {r.x[0], r.y[0]});
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k + 1 < r.x.size(); ++k)
        d = std::min(d, segmentDistance(p, {r.x[k], r.y[k]}, {r.x[k + 1], r.y[k + 1]}));
    return d;
}

std::optional<PathDistances> comparePath(const CrackPath& path, const Curve& r)
{
    if (path.points.empty() || r.x.empty()) return std::nullopt;
    PathDistances d;
    double sum = 0;
    for (const Point2& p : path.points)
    {
        const double e = polylineDistance(p, r);
        sum += e;
        d.max = std::max(d.max, e);
    }
    d.mean = sum / double(path.points.size());

    // the crack regions, each once (a crack through a plate's thickness
    // projects the same facet once per particle layer)
    std::map<std::array<long long, 8>, std::size_t> unique;
    const double grid = path.dp * 1e-3;
    for (std::size_t k = 0; k < path.regions.size(); ++k)
    {
        std::array<long long, 8> key;
        for (std::size_t c = 0; c < 4; ++c)
            for (std::size_t a = 0; a < 2; ++a) key[2 * c + a] = std::llround(path.regions[k][c][a] / grid);
        unique.emplace(key, k);
    }
    const double tinyArea = 1e-9 * path.dp * path.dp;
    auto toCrack = [&](const Point2& s) {
        ++d.referenceSamples;
        double e = std::numeric_limits<double>::infinity();
        for (const auto& entry : unique) e = std::min(e, regionDistance(s, path.regions[entry.second], tinyArea));
        d.referenceMax = std::max(d.referenceMax, e);
    };
    toCrack({r.x[0], r.y[0]});
    for (std::size_t k = 0; k + 1 < r.x.size(); ++k)
    {
        const Point2 a{r.x[k], r.y[k]}, b{r.x[k + 1], r.y[k + 1]};
        const std::size_t pieces = std::size_t(std::ceil(distance(a, b) / (0.5 * path.dp) - 1e-9));
        for (std::size_t q = 1; q <= pieces; ++q)
        {
            const double t = double(q) / double(pieces);
            toCrack({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
        }
    }
    d.hausdorff = std::max(d.max, d.referenceMax);
    return d;
}

std::vector<BodyOutline> bodyOutlines(const SampledState& state, const std::array<int, 2>& axes, double dp)
{
    const std::vector<CaseBody> bodies = caseBodies(state);
    const FieldArray& X = stateField(state, fieldName::referencePosition, 3);
    const FieldArray& slot = stateField(state, fieldName::springSlot);
    const FieldArray& body = stateField(state, fieldName::body);
    std::vector<BodyOutline> boxes(bodies.size());
    std::vector<bool> seen(bodies.size(), false);
    for (std::size_t i = 0; i < X.count(); ++i)
    {
        const double b = valueAsDouble(body, 0, i);
        if (valueAsDouble(slot, 0, i) < 0 || b < 0 || !(b < double(bodies.size()))) continue;
        const std::size_t k = std::size_t(b);
        BodyOutline& o = boxes[k];
        for (std::size_t a = 0; a < 2; ++a)
        {
            const double v = valueAsDouble(X, axes[a], i);
            o.lo[a] = seen[k] ? std::min(o.lo[a], v) : v;
            o.hi[a] = seen[k] ? std::max(o.hi[a], v) : v;
        }
        seen[k] = true;
    }
    std::vector<BodyOutline> out;
    for (std::size_t k = 0; k < bodies.size(); ++k)
    {
        if (!seen[k]) continue;
        BodyOutline o = boxes[k];
        o.name = bodies[k].name;
        for (std::size_t a = 0; a < 2; ++a)
        {
            o.lo[a] -= 0.5 * dp;
            o.hi[a] += 0.5 * dp;
        }
        out.push_back(o);
    }
    return out;
}

void writeCrackPathData(const std::string& file, const CrackPath& p)
{
    std::ostringstream os;
    os << "# crackSample: crack path of " << p.timeName << " (crackPath.H): the facet centres of the crack "
       << "surface projected on the " << axisNames[p.axes[0]] << axisNames[p.axes[1]] << " plane [m]\n"
       << "# " << axisNames[p.axes[0]] << " " << axisNames[p.axes[1]] << " firstBrokenTime\n";
    for (std::size_t k = 0; k < p.points.size(); ++k)
        os << number(p.points[k][0]) << " " << number(p.points[k][1]) << " " << number(p.firstBrokenTime[k]) << "\n";
    writeTextFile(file, os.str());
}

void plotCrackPath(const std::string& png, const std::string& dataFile, const CrackPath& p,
                   const std::vector<BodyOutline>& outlines, const Curve* reference, const std::string& referenceTitle)
{
    const std::string stem = (fs::path(png).parent_path() / fs::path(png).stem()).string();
    const std::string outlineFile = stem + ".outline.dat", referenceFile = stem + ".reference.dat";
    std::ostringstream box;
    box << "# bounding boxes of the solid bodies' reference positions widened by dp/2; one block per body\n";
    for (const BodyOutline& o : outlines)
        box << number(o.lo[0]) << " " << number(o.lo[1]) << "\n" << number(o.hi[0]) << " " << number(o.lo[1]) << "\n"
            << number(o.hi[0]) << " " << number(o.hi[1]) << "\n" << number(o.lo[0]) << " " << number(o.hi[1]) << "\n"
            << number(o.lo[0]) << " " << number(o.lo[1]) << "\n\n";
    writeTextFile(outlineFile, box.str());
    const std::string a = axisNames[p.axes[0]], b = axisNames[p.axes[1]];
    std::ostringstream gp;
    gp << "set terminal pngcairo size 1000,700 noenhanced font 'sans,11'\n"
       << "set output " << gnuplotQuoted(png) << "\n"
       << "set title " << gnuplotQuoted("crackSample: crack path at t = " + p.timeName + " s (broken springs' midpoints, " +
                                   a + b + " plane)") << "\n"
       << "set xlabel " << gnuplotQuoted(a + " [m]") << "\nset ylabel " << gnuplotQuoted(b + " [m]") << "\n"
       << "set size ratio -1\nset offsets graph 0.03, graph 0.03, graph 0.03, graph 0.03\nset grid\n"
       << "set key outside bottom center horizontal\n"
       << "set palette rgb 33,13,10\nset cblabel 'time first seen broken [s]'\n";
    if (p.points.empty()) gp << "set label 1 'no broken spring' at graph 0.5, graph 0.5 center\n";
    gp << "plot " << gnuplotQuoted(outlineFile) << " using 1:2 with lines lc rgb '#808080' lw 1.5 title 'bodies'";
    if (reference)
    {
        std::ostringstream ref;
        ref << "# the reference polyline [m]\n";
        for (std::size_t k = 0; k < reference->x.size(); ++k)
            ref << number(reference->x[k]) << " " << number(reference->y[k]) << "\n";
        writeTextFile(referenceFile, ref.str());
        gp << ", \\\n     " << gnuplotQuoted(referenceFile) << " using 1:2 with linespoints lc rgb 'black' lw 1.5 pt 6 ps 1"
           << " title " << gnuplotQuoted(referenceTitle);
    }
    if (!p.points.empty())
        gp << ", \\\n     " << gnuplotQuoted(dataFile)
           << " using 1:2:3 with points pt 7 ps 0.8 lc palette title 'crack (coloured by time first broken)'";
    gp << "\n";
    writeTextFile(stem + ".gp", gp.str());
    runGnuplotScript(stem + ".gp", png);
}
}
