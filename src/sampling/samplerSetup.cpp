#include "samplerSetup.H"
#include "gnuplotPlot.H"
#include "samplerRegistry.H"
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;

namespace sph
{
namespace
{
std::string valueText(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

// index of the sampled column `column` ("" = the first) that the entry
// `column` of the sub-dictionary `where` names
std::size_t columnIndex(const SamplerSetup& s, const std::vector<std::string>& columns, const std::string& column,
                        const std::string& where)
{
    if (column.empty()) return 0;
    const auto it = std::find(columns.begin(), columns.end(), column);
    if (it != columns.end()) return std::size_t(it - columns.begin());
    std::string list;
    for (const std::string& c : columns) list += " " + c;
    s.dict.subDict(where).fail("column", "sampler '" + s.sampler->name() + "' has no column '" + column +
                                             "'; its columns are:" + list);
}

// the sampled curve a metric measures and its result
MetricResult evaluateMetric(const SamplerSetup& s, const SampledSeries& series, std::size_t refColumn)
{
    Curve sampled;
    if (s.metric.needsReferenceCurve())
    {
        for (std::size_t i = 0; i < series.times.size(); ++i)
        {
            sampled.x.push_back(series.times[i] * s.reference.xScale);
            sampled.y.push_back(series.rows[i][refColumn] * s.reference.yScale);
        }
        return s.metric.function(sampled, s.referenceCurve, s.metric.filter);
    }
    const std::size_t column = columnIndex(s, series.columns, s.metric.column, "metric");
    for (std::size_t i = 0; i < series.times.size(); ++i)
    {
        sampled.x.push_back(series.times[i]);
        sampled.y.push_back(series.rows[i][column]);
    }
    return s.metric.scalarFunction(sampled, s.metric.referenceValue, s.metric.filter);
}

// "Martin & Moyce (1952)" or "period 0.276874"
std::string comparedWith(const SamplerSetup& s)
{
    if (s.metric.needsReferenceCurve()) return s.reference.title;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", s.metric.referenceValue);
    return s.metric.referenceKeyword + " " + buf;
}

// The metric's "name value" pairs under the plot's name, in lines of at most
// about 100 characters (a long line runs off the picture)
std::string titleWithMetric(const std::string& title, const SamplerReport& r)
{
    std::istringstream words(metricText(r.metric));
    std::string text = title, line = r.metricType + ":", name, value;
    for (words >> name; words >> value; name.clear(), words >> name)
    {
        const std::string pair = name + " " + value;
        if (line.size() + pair.size() > 100)
        {
            text += "\n" + line;
            line.clear();
        }
        line += (line.empty() ? "" : " ") + pair;
    }
    return text + "\n" + line + (name.empty() ? "" : " " + name);
}

void plot(const SamplerSetup& s, SamplerReport& r, const std::string& caseDir, std::size_t refColumn)
{
    PlotRequest req;
    req.png = (fs::path(samplerOutputDir(caseDir, r.name)) / (r.name + ".png")).string();
    req.title = r.name + " (" + r.type + ")";
    if (r.hasMetric) req.title = titleWithMetric(req.title, r);
    if (s.hasReference)
    {
        const std::string refData = (fs::path(samplerOutputDir(caseDir, r.name)) / (r.name + ".reference.dat")).string();
        std::string text = "# " + s.reference.title + ": " + s.reference.file + "\n# " + s.reference.xColumn + " " +
                           s.reference.yColumn + "\n";
        for (std::size_t k = 0; k < s.referenceCurve.x.size(); ++k)
            text += valueText(s.referenceCurve.x[k]) + " " + valueText(s.referenceCurve.y[k]) + "\n";
        writeTextFile(refData, text);
        req.xLabel = s.reference.xColumn + " = time * " + valueText(s.reference.xScale);
        req.yLabel = s.reference.yColumn + " = " + r.series.columns[refColumn] + " * " + valueText(s.reference.yScale);
        req.series.push_back({r.dataFile, 1, int(refColumn) + 2, s.reference.xScale, s.reference.yScale,
                              "sphFsiFoam " + r.series.columns[refColumn], false});
        req.series.push_back({refData, 1, 2, 1, 1, s.reference.title, true});
    }
    else if (s.hasMetric && !s.metric.column.empty())
    {
        // a scalar metric of one column (the plate's period of displacement_z): that column
        const std::size_t c = columnIndex(s, r.series.columns, s.metric.column, "metric");
        req.xLabel = "time [s]";
        req.yLabel = r.series.columns[c];
        req.series.push_back({r.dataFile, 1, int(c) + 2, 1, 1, r.series.columns[c], false});
    }
    else
    {
        req.xLabel = "time [s]";
        req.yLabel = r.series.columns.size() == 1 ? r.series.columns[0] : "value";
        for (std::size_t c = 0; c < r.series.columns.size(); ++c)
            req.series.push_back({r.dataFile, 1, int(c) + 2, 1, 1, r.series.columns[c], false});
    }
    plotPng(req);
    r.pngFile = req.png;
}
}

std::vector<SamplerSetup> readSamplerSetups(const Dictionary& samplers, const std::string& caseDir)
{
    std::vector<SamplerSetup> setups;
    for (const Entry& e : samplers.entries())
    {
        if (!e.isDict()) samplers.fail(e.keyword, "sampler '" + e.keyword + "' must be a dictionary { type ...; }");
        const Dictionary& d = *e.dict;
        SamplerSetup s;
        s.sampler = newSampler(e.keyword, d);
        s.dict = d;
        if (d.found("reference"))
        {
            s.hasReference = true;
            s.reference = readReferenceSpec(d.subDict("reference"), caseDir);
            s.referenceCurve = readReferenceCsv(s.reference.file, s.reference.xColumn, s.reference.yColumn,
                                                d.entry("reference").where, s.reference.select);
        }
        if (d.found("metric"))
        {
            s.metric = readMetricSpec(d.subDict("metric"));
            if (s.metric.needsReferenceCurve() && !s.hasReference)
                d.fail("metric", "a metric needs a reference { file ...; } to compare with (type " + s.metric.type +
                                     "; the scalar metrics give their reference value in metric { } instead)");
            s.hasMetric = true;
        }
        setups.push_back(std::move(s));
    }
    return setups;
}

SamplerReport newSamplerReport(const SamplerSetup& s, const std::string& dataFile)
{
    SamplerReport r;
    r.name = s.sampler->name();
    r.type = s.sampler->type();
    r.series.columns = s.sampler->columns();
    r.dataFile = dataFile;
    return r;
}

void finishSamplerReport(const SamplerSetup& s, SamplerReport& r, const std::string& caseDir, bool plotPng,
                         std::ostream& log)
{
    std::size_t refColumn = 0;
    if (s.hasReference) refColumn = columnIndex(s, r.series.columns, s.reference.column, "reference");
    if (s.hasMetric)
    {
        r.hasMetric = true;
        r.metricType = s.metric.type;
        r.metric = evaluateMetric(s, r.series, refColumn);
        r.metricFile = (fs::path(samplerOutputDir(caseDir, r.name)) / (r.name + ".metric")).string();
        writeTextFile(r.metricFile, metricFileText(r.metric));
        log << r.name << ": " << r.metricType << " against " << comparedWith(s) << ": " << metricText(r.metric)
            << "\nWrote " << r.metricFile << "\n";
        if (r.metric.missed)
            log << "Warning: " << r.metric.missed << " reference point(s) lie beyond the sampled curve "
                << "(not reached or outside the sampled times) and are not in the metric\n";
    }
    if (plotPng)
    {
        plot(s, r, caseDir, refColumn);
        log << "Wrote " << r.pngFile << "\n";
    }
}

std::vector<std::string> samplerFields(const std::vector<SamplerSetup>& setups, bool optional)
{
    std::vector<std::string> names;
    auto addOnce = [&](const std::vector<std::string>& more) {
        for (const std::string& name : more)
            if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    };
    for (const SamplerSetup& s : setups) addOnce(s.sampler->requiredFields());
    if (optional)
        for (const SamplerSetup& s : setups) addOnce(s.sampler->optionalFields());
    return names;
}
}
