#include "timeDirectories.H"
#include "sphCore/fatalError.H"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace sph
{
std::string timeName(double t, int precision)
{
    if (!std::isfinite(t))
        throw FatalError("Bad time", "time value " + std::to_string(t) + " is not finite");
    if (precision < 1 || precision > 17)
        throw FatalError("Bad time precision", "timePrecision " + std::to_string(precision) +
                                                   " is outside 1..17");
    if (t == 0) return "0";
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.*g", precision, t);
    return buf;
}

std::string stateFilePath(const std::string& caseDir, const std::string& timeName)
{
    return (fs::path(caseDir) / timeName / stateFileName).string();
}

// the number a folder name stands for, if it is a plain decimal/exponent number
static bool parseTimeName(const std::string& name, double& t)
{
    if (name.empty() || name.find_first_not_of("0123456789.eE+-") != std::string::npos) return false;
    char* end = nullptr;
    t = std::strtod(name.c_str(), &end);
    return end == name.c_str() + name.size() && std::isfinite(t);
}

std::vector<std::pair<double, std::string>> listTimes(const std::string& caseDir)
{
    std::error_code ec;
    if (!fs::is_directory(caseDir, ec))
        throw FatalError("Missing case directory", "case directory '" + caseDir + "' does not exist",
                         SourceLocation{caseDir});
    std::vector<std::pair<double, std::string>> times;
    for (const auto& entry : fs::directory_iterator(caseDir))
    {
        const std::string name = entry.path().filename().string();
        double t = 0;
        if (entry.is_directory() && parseTimeName(name, t) &&
            fs::is_regular_file(entry.path() / stateFileName, ec))
            times.emplace_back(t, name);
    }
    std::sort(times.begin(), times.end());
    return times;
}

std::pair<double, std::string> latestTime(const std::string& caseDir)
{
    const auto times = listTimes(caseDir);
    if (times.empty())
        throw FatalError("No time directories", "case directory '" + caseDir +
                                                    "' has no time folder holding " + stateFileName,
                         SourceLocation{caseDir});
    return times.back();
}

}
