#include "probeHistory.H"
#include "caseIO/timeDirectories.H"
#include "samplerRegistry.H"
#include "solverFunctions.H"
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

namespace fs = std::filesystem;

namespace sph
{
namespace
{
std::vector<SamplerSetup> readProbeHistoryDict(const std::string& caseDir)
{
    const std::string path = (fs::path(caseDir) / probeHistoryDictName).string();
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
        throw FatalError("Missing dictionary", "cannot find " + path + " (the samplers of probeHistory)",
                         SourceLocation{path});
    const Dictionary top = Dictionary::readFile(path);
    top.checkKeywords({"samplers"});
    std::vector<SamplerSetup> setups = readSamplerSetups(top.subDict("samplers"), caseDir);
    if (setups.empty())
    {
        std::string types;
        for (const std::string& t : samplerTypeNames()) types += " " + t;
        top.fail("samplers", "no samplers are defined; valid sampler types:" + types);
    }
    return setups;
}

std::string valueText(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

// probeHistory on written states: every sampler samples every selected time
std::vector<SamplerReport> sampleWrittenStates(const ProbeHistoryOptions& options, std::vector<SamplerSetup>& setups,
                                               std::ostream& log)
{
    const std::string& caseDir = options.caseDir;
    const auto all = listTimes(caseDir);
    const auto times = selectTimes(caseDir, options.times);

    const std::vector<std::string> required = samplerFields(setups, false);

    const SampledState initial = readSampledState(caseDir, all.front().first, all.front().second, required);
    std::vector<SamplerReport> reports;
    for (SamplerSetup& s : setups)
    {
        s.sampler->start(initial);
        reports.push_back(newSamplerReport(s, samplerDataPath(caseDir, s.sampler->name(), times.front().second)));
        log << "Sampler " << s.sampler->name() << " (" << s.sampler->type() << ")\n";
        for (const std::string& line : s.sampler->description()) log << "    " << line << "\n";
    }
    log << "\n";

    for (const auto& t : times)
    {
        const SampledState state =
            t.second == initial.timeName ? initial : readSampledState(caseDir, t.first, t.second, required);
        log << "Time = " << t.second << "\n";
        for (std::size_t k = 0; k < setups.size(); ++k)
        {
            const std::vector<double> row = setups[k].sampler->sample(state);
            SampledSeries& series = reports[k].series;
            series.times.push_back(state.time);
            series.rows.push_back(row);
            log << "    " << reports[k].name << ":";
            for (std::size_t c = 0; c < row.size() && c < 6; ++c) log << " " << series.columns[c] << " " << valueText(row[c]);
            log << (row.size() > 6 ? " ..." : "") << "\n";
        }
    }
    log << "\n";
    for (std::size_t k = 0; k < setups.size(); ++k)
    {
        writeSamplerData(reports[k].dataFile, *setups[k].sampler, reports[k].series);
        log << "Wrote " << reports[k].dataFile << "\n";
    }
    return reports;
}

// the start-time folders of postProcessing/<name> that hold <name>.dat, in time order
std::vector<std::pair<double, std::string>> startTimeFolders(const std::string& caseDir, const std::string& name)
{
    std::vector<std::pair<double, std::string>> folders;
    std::error_code ec;
    const fs::path dir = samplerOutputDir(caseDir, name);
    for (const auto& e : fs::directory_iterator(dir, ec))
    {
        const std::string folder = e.path().filename().string();
        char* end = nullptr;
        const double t = std::strtod(folder.c_str(), &end);
        if (end == folder.c_str() || *end != '\0') continue;
        if (fs::is_regular_file(e.path() / (name + ".dat"), ec)) folders.emplace_back(t, folder);
    }
    std::sort(folders.begin(), folders.end());
    return folders;
}

// probeHistory -functions: the series the solver sampled in the loop, every
// start-time folder concatenated in time order (a later folder, a restarted
// run, replaces the rows of earlier ones from its first time on), written
// to postProcessing/<name>/<name>.all.dat
std::vector<SamplerReport> collectFunctionSeries(const ProbeHistoryOptions& options,
                                                 const std::vector<SamplerSetup>& setups, std::ostream& log)
{
    const std::string& caseDir = options.caseDir;
    std::vector<SamplerReport> reports;
    for (const SamplerSetup& s : setups)
    {
        const std::string name = s.sampler->name();
        const auto folders = startTimeFolders(caseDir, name);
        if (folders.empty())
            s.dict.fail("type", "function '" + name + "' has no output: no postProcessing/" + name +
                                    "/<startTime>/" + name + ".dat in '" + caseDir + "' (run sphFsiFoam first)");
        SampledSeries all;
        for (std::size_t k = 0; k < folders.size(); ++k)
        {
            const std::string path = samplerDataPath(caseDir, name, folders[k].second);
            const SampledSeries part = readSamplerData(path);
            if (k == 0) all.columns = part.columns;
            if (part.columns != all.columns)
                throw FatalError("Bad sampler data", "the columns of " + path + " differ from those of " +
                                 samplerDataPath(caseDir, name, folders[0].second), SourceLocation{path});
            const double next = k + 1 < folders.size() ? folders[k + 1].first : 0;
            for (std::size_t r = 0; r < part.times.size(); ++r)
                if (k + 1 == folders.size() || part.times[r] < next)
                {
                    all.times.push_back(part.times[r]);
                    all.rows.push_back(part.rows[r]);
                }
            log << "Read " << path << " (" << part.times.size() << " rows)\n";
        }
        SamplerReport r;
        r.name = name;
        r.type = s.sampler->type();
        r.series = std::move(all);
        r.dataFile = (fs::path(samplerOutputDir(caseDir, name)) / (name + ".all.dat")).string();
        writeSamplerData(r.dataFile, *s.sampler, r.series);
        log << "Wrote " << r.dataFile << " (" << r.series.times.size() << " rows from " << folders.size()
            << " start time" << (folders.size() > 1 ? "s" : "") << ")\n";
        reports.push_back(std::move(r));
    }
    return reports;
}
}

std::vector<SamplerReport> runProbeHistory(const ProbeHistoryOptions& options, std::ostream& log)
{
    listTimes(options.caseDir);  // FatalError for a missing case directory, before its dictionaries
    std::vector<SamplerSetup> setups;
    if (options.functions)
    {
        setups = readFunctionSetups(options.caseDir);
        if (setups.empty())
            throw FatalError("No functions", "system/controlDict of case '" + options.caseDir +
                             "' has no functions { } (the samplers the solver runs in the time loop)",
                             SourceLocation{(fs::path(options.caseDir) / "system" / "controlDict").string()});
    }
    else
        setups = readProbeHistoryDict(options.caseDir);
    std::vector<SamplerReport> reports =
        options.functions ? collectFunctionSeries(options, setups, log) : sampleWrittenStates(options, setups, log);
    for (std::size_t k = 0; k < setups.size(); ++k)
        finishSamplerReport(setups[k], reports[k], options.caseDir, options.plot, log);
    return reports;
}
}
