#include "solverFunctions.H"
#include "caseIO/timeDirectories.H"
#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;

namespace sph
{
namespace
{
inline constexpr const char* intervalKeyword = "executeInterval";

Dictionary controlDict(const std::string& caseDir)
{
    return Dictionary::readFile((fs::path(caseDir) / "system" / "controlDict").string());
}

long executeInterval(const Dictionary& d)
{
    const long n = d.getIntOr(intervalKeyword, 1);
    if (n < 1) d.fail(intervalKeyword, "executeInterval must be a whole number of steps >= 1");
    return n;
}
}

std::vector<SamplerSetup> readFunctionSetups(const std::string& caseDir)
{
    const Dictionary d = controlDict(caseDir);
    if (!d.found(functionsKeyword)) return {};
    const Dictionary& functions = d.subDict(functionsKeyword);
    std::vector<SamplerSetup> setups = readSamplerSetups(functions, caseDir);
    for (const SamplerSetup& s : setups) executeInterval(s.dict);
    return setups;
}

SolverFunctions::SolverFunctions(const std::string& caseDir) : caseDir_(caseDir)
{
    std::vector<SamplerSetup> setups = readFunctionSetups(caseDir);
    requiredFields_ = samplerFields(setups, false);
    sampledFields_ = samplerFields(setups, true);
    for (SamplerSetup& s : setups)
    {
        Function f;
        f.interval = executeInterval(s.dict);
        f.setup = std::move(s);
        functions_.push_back(std::move(f));
    }
}

bool SolverFunctions::due(long index) const
{
    return std::any_of(functions_.begin(), functions_.end(), [&](const Function& f) { return index % f.interval == 0; });
}

void SolverFunctions::start(const SampledState& current, const std::string& startTimeName)
{
    if (functions_.empty()) return;
    const auto times = listTimes(caseDir_);
    const bool fromCurrent = times.empty() || times.front().second == current.timeName;
    const SampledState first =
        fromCurrent ? SampledState() : readSampledState(caseDir_, times.front().first, times.front().second, requiredFields());
    for (Function& f : functions_)
    {
        f.setup.sampler->start(fromCurrent ? current : first);
        f.report = newSamplerReport(f.setup, samplerDataPath(caseDir_, f.setup.sampler->name(), startTimeName));
        sampleOne(f, current);
    }
}

void SolverFunctions::sample(const SampledState& state, long index, bool last)
{
    for (Function& f : functions_)
        if (index % f.interval == 0 || last) sampleOne(f, state);
}

void SolverFunctions::sampleOne(Function& f, const SampledState& state)
{
    SampledSeries& series = f.report.series;
    if (!series.times.empty() && series.times.back() == state.time) return;
    series.times.push_back(state.time);
    series.rows.push_back(f.setup.sampler->sample(state));
}

void SolverFunctions::write() const
{
    for (const Function& f : functions_) writeSamplerData(f.report.dataFile, *f.setup.sampler, f.report.series);
}

std::vector<std::string> SolverFunctions::dataFiles() const
{
    std::vector<std::string> files;
    for (const Function& f : functions_) files.push_back(f.report.dataFile);
    return files;
}
}
