#include "crackSample.H"
#include "caseIO/stateFile.H"
#include "caseIO/timeDirectories.H"
#include "dictionary/dictionary.H"
#include "samplerOutput.H"
#include "stateFieldAccess.H"
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;

namespace sph
{
namespace
{
bool hasFractureFields(const StateInfo& info)
{
    for (const FieldInfo& f : info.fields)
        if (f.name == damageFieldName || f.name == brokenSpringsFieldName) return true;
    return false;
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
    dict.checkKeywords({"damageThreshold"});
    const double threshold = dict.getScalarOr("damageThreshold", 0.0);
    log << "damageThreshold " << threshold << ": a solid particle is damaged when D > " << threshold << "\n\n";

    CrackSampleReport report;
    const auto times = selectTimes(caseDir, options.times);
    std::vector<std::string> without;
    for (const auto& t : times)
    {
        const std::string path = stateFilePath(caseDir, t.second);
        const StateInfo info = readStateInfo(path);
        if (!hasFractureFields(info))
        {
            without.push_back(t.second);
            continue;
        }
        CrackSampleRow row{t.first, t.second, summariseFracture(readState(path), threshold)};
        const FractureSummary& s = row.summary;
        char buf[256];
        std::snprintf(buf, sizeof buf, "Time = %s: %zu solid particles, %zu damaged (fraction %.4g), max D %.4g, mean D %.4g",
                      t.second.c_str(), s.solidParticles, s.damagedParticles, s.damagedFraction, s.maxDamage,
                      s.meanDamage);
        log << buf;
        if (s.hasBrokenSprings) log << ", " << s.brokenSprings << " broken springs";
        log << "\n";
        report.rows.push_back(row);
    }
    if (!without.empty())
    {
        log << "\nNote: " << without.size() << " of " << times.size() << " selected states carry no fracture fields ('"
            << damageFieldName << "', '" << brokenSpringsFieldName << "'):";
        for (const std::string& n : without) log << " " << n;
        log << "\nNothing to sample there (the solver writes them once the pseudo-spring fracture is on).\n";
    }
    if (report.rows.empty()) return report;

    std::ostringstream os;
    os << "# crackSample: fracture of the solid particles; damaged: D > " << threshold
       << "; brokenSprings -1: the state has no brokenSprings field\n"
       << "# Time            solidParticles   damaged          damagedFraction  maxDamage        meanDamage       brokenSprings\n";
    for (const CrackSampleRow& r : report.rows)
    {
        char buf[256];
        std::snprintf(buf, sizeof buf, "%-16.9g %-16zu %-16zu %-16.9g %-16.9g %-16.9g %lld\n", r.time,
                      r.summary.solidParticles, r.summary.damagedParticles, r.summary.damagedFraction,
                      r.summary.maxDamage, r.summary.meanDamage, r.summary.hasBrokenSprings ? r.summary.brokenSprings : -1LL);
        os << buf;
    }
    report.dataFile = (fs::path(caseDir) / "postProcessing" / "crackSample" / report.rows.front().timeName /
                       "crackSample.dat").string();
    writeTextFile(report.dataFile, os.str());
    log << "Wrote " << report.dataFile << "\n";
    return report;
}
}
