#include "crackSample.H"
#include "caseBodies.H"
#include "caseIO/stateFile.H"
#include "caseIO/timeDirectories.H"
#include "dictionary/dictionary.H"
#include "gnuplotPlot.H"
#include "samplerOutput.H"
#include "stateFieldAccess.H"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

namespace fs = std::filesystem;

namespace sph
{
namespace
{
bool hasFractureFields(const StateInfo& info)
{
    for (const FieldInfo& f : info.fields)
        if (f.name == damageFieldName || f.name == brokenSpringMaskFieldName) return true;
    return false;
}

std::string number(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

std::string optionalText(const std::optional<double>& v) { return v ? number(*v) : std::string("none"); }

// the crack settings for one state: body resolved (a solid one) and dp
CrackTipSettings settingsFor(const SampledState& state, const Dictionary& crack, CrackTipSettings s)
{
    if (!s.bodyName.empty())
    {
        s.body = bodyIndex(state, crack, "body");
        const CaseBody b = caseBodies(state)[std::size_t(s.body)];
        if (b.kind != "solid")
            crack.fail("body", "body '" + b.name + "' is a " + b.kind + " body; the crack analysis needs a solid one");
    }
    if (!(s.dp > 0)) s.dp = numericAttribute(state, "dp");
    return s;
}

void logCrack(const CrackHistoryEntry& e, std::ostream& log)
{
    const CrackTipState& c = e.state;
    char buf[256];
    if (!c.hasTip())
    {
        log << "    crack: no tip (" << c.damagedAhead << " damaged particles ahead of the origin)"
            << (c.initiated ? ", initiated" : "") << "\n";
        return;
    }
    const auto& x = c.leadingTip().position;
    std::snprintf(buf, sizeof buf, "    crack: %d branch%s, %zu tip%s, length %.6g, leading tip (%.6g %.6g %.6g)",
                  c.branches, c.branches == 1 ? "" : "es", c.tips.size(), c.tips.size() == 1 ? "" : "s",
                  c.crackLength(), x[0], x[1], x[2]);
    log << buf;
    if (e.hasSpeed) log << ", tip speed " << number(e.tipSpeed);
    log << "\n";
}

void logFragments(const FragmentState& f, std::ostream& log)
{
    log << "    fragments: " << f.fragments() << ", debris " << f.debris() << " particles";
    for (const BodyFragments& b : f.bodies)
    {
        log << "; " << b.name << ":";
        for (std::size_t n : b.sizes) log << " " << n;
        if (b.sizes.empty()) log << " none";
    }
    log << "\n";
}

std::string sizesText(const std::vector<std::size_t>& sizes)
{
    std::string s = "(";
    for (std::size_t k = 0; k < sizes.size(); ++k) s += (k ? " " : "") + std::to_string(sizes[k]);
    return s + ")";
}

std::string areaColumn(const CrackSampleRow& r) { return r.crackArea ? number(*r.crackArea) : std::string("-1"); }

long long fragmentColumn(const CrackSampleRow& r, std::size_t (FragmentState::*count)() const)
{
    return r.fragments ? (long long)((*r.fragments.*count)()) : -1LL;
}

std::string dataText(const CrackSampleReport& report, double threshold)
{
    std::ostringstream os;
    os << "# crackSample: fracture of the solid particles; damaged: D > " << threshold
       << "; brokenSprings -1: the state has no " << brokenSpringMaskFieldName << " field\n";
    if (report.crackAnalysed)
        os << "# crack tips (crackTips.H): leading tip; nan: no tip (tipSpeed: no tip here or at the previous time)\n";
    os << "# fragments (fragments.H): components of the intact pseudo-springs of >= "
       << report.fragmentSettings.minParticles << " particles; debris: particles in smaller ones; "
          "-1: the state has no referencePosition, springSlot, brokenSpringMask or body field\n";
    os << "# crackArea (crackSurface.H) [m^2]: facets of side dp of the broken springs of length <= "
       << number(report.surfaceSettings.facetSpringLength) << " dp; -1 as for fragments\n";
    os << "# Time            solidParticles   damaged          damagedFraction  maxDamage        meanDamage       brokenSprings    ";
    if (report.crackAnalysed)
        os << "branches         crackLength      tipX             tipY             tipZ             tipSpeed         ";
    os << "fragments        debris           largestFragment  secondFragment   crackArea\n";
    for (std::size_t k = 0; k < report.rows.size(); ++k)
    {
        const CrackSampleRow& r = report.rows[k];
        char buf[512];
        std::snprintf(buf, sizeof buf, "%-16.9g %-16zu %-16zu %-16.9g %-16.9g %-16.9g %-16lld", r.time,
                      r.summary.solidParticles, r.summary.damagedParticles, r.summary.damagedFraction,
                      r.summary.maxDamage, r.summary.meanDamage,
                      r.summary.hasBrokenSpringMask ? r.summary.brokenSprings : -1LL);
        os << buf;
        if (report.crackAnalysed)
        {
            const CrackHistoryEntry& e = report.crack.entries()[k];
            const bool tip = e.state.hasTip();
            const auto x = tip ? e.state.leadingTip().position : std::array<double, 3>{};
            std::snprintf(buf, sizeof buf, " %-16d %-16.9g %-16s %-16s %-16s %-16s", e.state.branches,
                          e.state.crackLength(), tip ? number(x[0]).c_str() : "nan",
                          tip ? number(x[1]).c_str() : "nan", tip ? number(x[2]).c_str() : "nan",
                          e.hasSpeed ? number(e.tipSpeed).c_str() : "nan");
            os << buf;
        }
        std::snprintf(buf, sizeof buf, " %-16lld %-16lld %-16lld %-16lld %s",
                      fragmentColumn(r, &FragmentState::fragments), fragmentColumn(r, &FragmentState::debris),
                      fragmentColumn(r, &FragmentState::largest), fragmentColumn(r, &FragmentState::second),
                      areaColumn(r).c_str());
        os << buf << "\n";
    }
    return os.str();
}

// against the crack dictionary's initiationReference and branchingReference:
// the signed errors (time - reference) and timingError, the larger of their
// sizes (the one figure a parameter study ranks by); "none" where a time
// is missing (no crack, no branching)
std::string timingErrorsText(const CrackHistory& h, const CrackTipSettings& cs)
{
    std::string s;
    std::optional<double> initiation, branching;
    if (cs.initiationReference > 0)
    {
        if (h.initiationTime()) initiation = *h.initiationTime() - cs.initiationReference;
        s += "initiationReference " + number(cs.initiationReference) + "\n";
        s += "initiationError  " + optionalText(initiation) + "\n";
    }
    if (cs.branchingReference > 0)
    {
        if (h.branchingTime()) branching = *h.branchingTime() - cs.branchingReference;
        s += "branchingReference " + number(cs.branchingReference) + "\n";
        s += "branchingError   " + optionalText(branching) + "\n";
    }
    if (cs.initiationReference > 0 || cs.branchingReference > 0)
    {
        const bool complete = (cs.initiationReference <= 0 || initiation) && (cs.branchingReference <= 0 || branching);
        std::optional<double> worst;
        if (complete) worst = std::max(initiation ? std::fabs(*initiation) : 0.0, branching ? std::fabs(*branching) : 0.0);
        s += "timingError      " + optionalText(worst) + "\n";
    }
    return s;
}

std::string summaryText(const CrackSampleReport& r)
{
    std::string s = "# crackSample: times in s, lengths in m, speeds in m/s\n";
    if (r.crackAnalysed)
    {
        const CrackHistory& h = r.crack;
        s += "# crack-tip analysis (crackTips.H)\n";
        s += "initiationTime   " + optionalText(h.initiationTime()) + "\n";
        s += "branchingTime    " + optionalText(h.branchingTime()) + "\n";
        s += "maxTipSpeed      " + optionalText(h.maxTipSpeed()) + "\n";
        s += "maxTipSpeedTime  " + optionalText(h.maxTipSpeedTime()) + "\n";
        s += "finalCrackLength " + number(h.finalCrackLength()) + "\n";
        if (r.crackSettings.rayleighSpeed > 0) s += "rayleighSpeed    " + number(r.crackSettings.rayleighSpeed) + "\n";
        s += timingErrorsText(h, r.crackSettings);
    }
    if (r.fragmentsCounted)
    {
        const std::optional<FragmentDetachment>& d = r.detachment;
        s += "# fragments (fragments.H): detachment = the first state where a body has two fragments or more\n";
        s += "minFragmentParticles " + std::to_string(r.fragmentSettings.minParticles) + "\n";
        s += "detachmentTime       " + (d ? number(d->time) : std::string("none")) + "\n";
        s += "detachmentBody       " + (d ? d->body.name : std::string("none")) + "\n";
        s += "detachmentFragments  " + (d ? sizesText(d->body.sizes) : std::string("none")) + "\n";
        if (r.fragmentSettings.detachmentReference > 0)
        {
            // signed (time - reference); none without a detachment
            std::optional<double> error;
            if (d) error = d->time - r.fragmentSettings.detachmentReference;
            s += "detachmentReference  " + number(r.fragmentSettings.detachmentReference) + "\n";
            s += "detachmentError      " + optionalText(error) + "\n";
        }
        for (auto row = r.rows.rbegin(); row != r.rows.rend(); ++row)
            if (row->fragments)
            {
                s += "finalFragments       " + std::to_string(row->fragments->fragments()) + "\n";
                s += "# crack surface (crackSurface.H): facets of side dp of the broken nearest-neighbour springs\n";
                s += "finalCrackArea       " + areaColumn(*row) + "\n";
                s += "crackSurfaceSeries   " + r.surfaceSeriesFile + "\n";
                break;
            }
    }
    if (r.path)
    {
        const std::optional<PathDistances>& d = r.pathDistances;
        auto distance = [&](double PathDistances::*v) { return d ? number((*d).*v) : std::string("none"); };
        s += "# crack path (crackPath.H): facet centres of the last state's crack surface, projected; distances "
             "in the plane\n";
        s += "pathTime                 " + r.path->timeName + "\n";
        s += "pathPlane                " + r.pathSettings.plane + "\n";
        s += "pathPoints               " + std::to_string(r.path->points.size()) + "\n";
        if (r.pathSettings.hasReference)
        {
            s += "pathReference            " + r.pathSettings.reference.file + "\n";
            s += "pathMeanDistance         " + distance(&PathDistances::mean) + "\n";
            s += "pathMaxDistance          " + distance(&PathDistances::max) + "\n";
            s += "pathReferenceMaxDistance " + distance(&PathDistances::referenceMax) + "\n";
            s += "pathHausdorffDistance    " + distance(&PathDistances::hausdorff) + "\n";
        }
    }
    s += "states           " + std::to_string(r.rows.size()) + "\n";
    return s;
}

std::string plotSpeed(const CrackSampleReport& r, const std::string& caseDir)
{
    const std::string dir = samplerOutputDir(caseDir, "crackSample");
    PlotRequest req;
    req.png = (fs::path(dir) / "crackSample.png").string();
    req.title = "crackSample: leading crack-tip speed";
    req.xLabel = "time [s]";
    req.yLabel = "tip speed [m/s]";
    req.series.push_back({r.dataFile, 1, 13, 1, 1, "tip speed |x_t - x_(t-dt)| / dt", false});
    if (r.crackSettings.rayleighSpeed > 0)
    {
        const std::string line = (fs::path(dir) / "crackSample.rayleigh.dat").string();
        const std::string c = number(r.crackSettings.rayleighSpeed);
        writeTextFile(line, "# rayleighSpeed of system/crackSampleDict, as a line over the sampled times\n" +
                                number(r.rows.front().time) + " " + c + "\n" + number(r.rows.back().time) + " " + c + "\n");
        req.series.push_back({line, 1, 2, 1, 1, "Rayleigh wave speed " + c + " m/s", false});
    }
    plotPng(req);
    return req.png;
}
}

CrackSampleReport runCrackSample(const CrackSampleOptions& options, std::ostream& log)
{
    const std::string& caseDir = options.caseDir;
    listTimes(caseDir);  // FatalError for a missing case directory
    const std::string dictPath = (fs::path(caseDir) / crackSampleDictName).string();
    std::error_code ec;
    if (!fs::is_regular_file(dictPath, ec))
        throw FatalError("Missing dictionary", "cannot find " + dictPath + " (the settings of crackSample)",
                         SourceLocation{dictPath});
    const Dictionary dict = Dictionary::readFile(dictPath);
    dict.checkKeywords({"damageThreshold", "crack", "fragments", "surface", "path"});
    const double threshold = dict.getScalarOr("damageThreshold", 0.0);
    log << "damageThreshold " << threshold << ": a solid particle is damaged when D > " << threshold << "\n";
    CrackSampleReport report;
    const Dictionary* crack = dict.found("crack") ? &dict.subDict("crack") : nullptr;
    if (crack)
    {
        report.crackAnalysed = true;
        report.crackSettings = readCrackTipSettings(*crack, threshold);
        log << "crack tips from " << crack->describe() << "\n";
    }
    const Dictionary* path = dict.found("path") ? &dict.subDict("path") : nullptr;
    std::optional<Curve> reference;  // read first: a bad file stops before the states are read
    if (path)
    {
        report.pathAnalysed = true;
        report.pathSettings = readCrackPathSettings(*path, caseDir);
        log << "crack path on the " << report.pathSettings.plane << " plane from " << path->describe() << "\n";
        if (report.pathSettings.hasReference)
        {
            reference = readCrackPathReference(report.pathSettings);
            log << "reference crack path: " << reference->x.size() << " vertices from "
                << report.pathSettings.reference.file << "\n";
        }
    }
    if (options.plot && !crack && !path)
        dict.fail("crack", "-plot draws the crack-tip speed, which needs the crack sub-dictionary (crackTips.H), "
                           "and the crack path, which needs the path sub-dictionary (crackPath.H); there is neither");
    if (dict.found("fragments")) report.fragmentSettings = readFragmentSettings(dict.subDict("fragments"));
    if (dict.found("surface")) report.surfaceSettings = readCrackSurfaceSettings(dict.subDict("surface"));
    log << "fragments: components of the intact pseudo-springs of >= " << report.fragmentSettings.minParticles
        << " particles\n";
    log << "\n";

    const auto times = selectTimes(caseDir, options.times);
    std::vector<std::string> without;
    std::optional<FragmentAnalysis> fragments;
    std::optional<CrackSurfaceTracker> surfaces;
    std::vector<std::pair<double, std::string>> surfaceFiles;  // (time, .vtp name) for the .pvd
    fs::path out;                                               // postProcessing/crackSample/<startTime>
    std::optional<SampledState> lastSurfaceState;
    std::optional<CrackSurface> lastSurface;
    for (const auto& t : times)
    {
        const std::string path = stateFilePath(caseDir, t.second);
        if (!hasFractureFields(readStateInfo(path)))
        {
            without.push_back(t.second);
            continue;
        }
        SampledState state = readSampledState(caseDir, t.first, t.second, {});
        if (report.rows.empty()) out = fs::path(caseDir) / "postProcessing" / "crackSample" / t.second;
        CrackSampleRow row{t.first, t.second, summariseFracture(state.fields, threshold), {}, {}, {}};
        const FractureSummary& s = row.summary;
        char buf[256];
        std::snprintf(buf, sizeof buf, "Time = %s: %zu solid particles, %zu damaged (fraction %.4g), max D %.4g, mean D %.4g",
                      t.second.c_str(), s.solidParticles, s.damagedParticles, s.damagedFraction, s.maxDamage,
                      s.meanDamage);
        log << buf;
        if (s.hasBrokenSpringMask) log << ", " << s.brokenSprings << " broken springs";
        log << "\n";
        if (crack)
        {
            const CrackTipSettings cs = settingsFor(state, *crack, report.crackSettings);
            stateField(state, fieldName::position);  // located errors for missing fields
            stateField(state, damageFieldName);
            if (cs.body >= 0) stateField(state, fieldName::body);
            logCrack(report.crack.add(t.first, analyseCrackTips(state.fields, cs, cs.dp)), log);
        }
        if (hasFragmentFields(state.fields))
        {
            if (!fragments)
            {
                report.springRadius = caseSpringRadius(state, caseDir);
                fragments.emplace(state, report.fragmentSettings, report.springRadius, caseMinimumImage(caseDir));
                log << "    pseudo-spring network rebuilt from this state: " << fragments->network().particleCount()
                    << " slots, " << fragments->network().springCount() / 2 << " springs of length <= "
                    << number(report.springRadius) << " m\n";
            }
            row.fragments = fragments->analyse(state);
            report.fragmentsCounted = true;
            logFragments(*row.fragments, log);
            if (const BodyFragments* b = row.fragments->detachedBody(); b && !report.detachment)
                report.detachment = FragmentDetachment{t.first, t.second, *b};
            if (!surfaces)
                surfaces.emplace(fragments->network(), report.surfaceSettings, caseParticleSpacing(state, caseDir),
                                 fragments->image());
            CrackSurface surface = surfaces->surface(state);
            const std::string name = "crackSurface_" + t.second + ".vtp";
            row.crackArea = surface.area();
            row.surfaceFile = (out / "surface" / name).string();
            writeCrackSurfaceVtp(row.surfaceFile, surface);
            surfaceFiles.emplace_back(t.first, name);
            log << "    crack surface: " << surface.facets.size() << " facets, area " << number(surface.area())
                << " m^2 -> " << row.surfaceFile << "\n";
            lastSurface = std::move(surface);
            lastSurfaceState = std::move(state);
        }
        report.rows.push_back(row);
    }
    if (!without.empty())
    {
        log << "\nNote: " << without.size() << " of " << times.size() << " selected states carry no fracture fields ('"
            << damageFieldName << "', '" << brokenSpringMaskFieldName << "'):";
        for (const std::string& n : without) log << " " << n;
        log << "\nNothing to sample there (the solver writes them once the pseudo-spring fracture is on).\n";
    }
    if (path && !lastSurface)
        path->fail("plane", "the crack path is drawn from the broken pseudo-springs, and none of the " +
                                std::to_string(times.size()) + " selected states has the fields " +
                                fieldName::referencePosition + ", " + fieldName::springSlot + ", " +
                                fieldName::brokenSpringMask + " and " + fieldName::body +
                                " (the solver's states with the pseudo-spring fracture on)");
    if (report.rows.empty()) return report;

    if (!surfaceFiles.empty())
    {
        report.surfaceSeriesFile = (out / "surface" / "crackSurface.pvd").string();
        writeCrackSurfacePvd(report.surfaceSeriesFile, surfaceFiles);
        log << "\nWrote " << report.surfaceSeriesFile << " (" << surfaceFiles.size()
            << " crack surfaces; open it in ParaView)\n";
    }
    if (path)
    {
        report.path = projectCrackPath(*lastSurface, report.pathSettings.axes);
        report.pathDataFile = (out / "crackPath.dat").string();
        writeCrackPathData(report.pathDataFile, *report.path);
        log << "Wrote " << report.pathDataFile << " (crack path of " << report.path->timeName << ", "
            << report.path->points.size() << " points)\n";
        if (reference) report.pathDistances = comparePath(*report.path, *reference);
    }
    report.dataFile = (out / "crackSample.dat").string();
    writeTextFile(report.dataFile, dataText(report, threshold));
    log << "\nWrote " << report.dataFile << "\n";
    if (!crack && !report.fragmentsCounted) return report;

    const std::string summary = summaryText(report);
    report.summaryFile = (out / "crackSample.summary").string();
    writeTextFile(report.summaryFile, summary);
    log << "Wrote " << report.summaryFile << ":\n";
    std::istringstream lines(summary);
    for (std::string line; std::getline(lines, line);)
        if (line.empty() || line[0] != '#') log << "    " << line << "\n";
    if (const auto v = report.crack.maxTipSpeed(); v && report.crackSettings.rayleighSpeed > 0)
        log << "    maxTipSpeed / rayleighSpeed = " << number(*v / report.crackSettings.rayleighSpeed) << "\n";
    if (options.plot && crack)
    {
        report.pngFile = plotSpeed(report, caseDir);
        log << "Wrote " << report.pngFile << "\n";
    }
    if (options.plot && path)
    {
        report.pathPngFile = (fs::path(samplerOutputDir(caseDir, "crackSample")) / "crackPath.png").string();
        const double dp = lastSurface->side;
        plotCrackPath(report.pathPngFile, report.pathDataFile, *report.path,
                      bodyOutlines(*lastSurfaceState, report.pathSettings.axes, dp), reference ? &*reference : nullptr,
                      report.pathSettings.reference.title);
        log << "Wrote " << report.pathPngFile << "\n";
    }
    return report;
}
}
