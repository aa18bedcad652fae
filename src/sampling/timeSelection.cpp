#include "timeSelection.H"
#include "caseIO/timeDirectories.H"
#include "sphCore/fatalError.H"
#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace sph
{
namespace
{
bool parseNumber(const std::string& s, double& v)
{
    if (s.empty()) return false;
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size() && std::isfinite(v);
}

[[noreturn]] void badItem(const std::string& item, const std::string& argument)
{
    throw FatalError("Bad -time", "cannot read '" + item + "' in -time '" + argument +
                                      "': expected a time v, a range a:b, a: or :b, separated by commas");
}

// inclusive range test with a tolerance for times written with 6 significant digits
bool inRange(const TimeSelection::Item& r, double t)
{
    const double tol = 1e-9 * std::max(1.0, std::fabs(t));
    return (!r.hasLower || t >= r.lower - tol) && (!r.hasUpper || t <= r.upper + tol);
}
}

TimeSelection parseTimeSelection(const std::string& argument, bool latestTime)
{
    TimeSelection sel;
    sel.latestTime = latestTime;
    std::string text = argument;
    std::replace(text.begin(), text.end(), ',', ' ');
    std::size_t pos = 0;
    while (true)
    {
        pos = text.find_first_not_of(" \t", pos);
        if (pos == std::string::npos) break;
        const std::size_t end = std::min(text.find_first_of(" \t", pos), text.size());
        const std::string item = text.substr(pos, end - pos);
        pos = end;
        TimeSelection::Item it;
        const std::size_t colon = item.find(':');
        if (colon == std::string::npos)
        {
            if (!parseNumber(item, it.lower)) badItem(item, argument);
            it.single = true;
            it.upper = it.lower;
        }
        else
        {
            const std::string a = item.substr(0, colon), b = item.substr(colon + 1);
            if (a.empty() && b.empty()) badItem(item, argument);
            if (!a.empty() && !parseNumber(a, it.lower)) badItem(item, argument);
            if (!b.empty() && !parseNumber(b, it.upper)) badItem(item, argument);
            it.hasLower = !a.empty();
            it.hasUpper = !b.empty();
            if (it.hasLower && it.hasUpper && it.upper < it.lower) badItem(item, argument);
        }
        sel.items.push_back(it);
    }
    if (sel.items.empty() && !latestTime)
        throw FatalError("Bad -time", "-time needs a time, a range a:b, a: or :b (got '" + argument + "')");
    return sel;
}

std::vector<std::pair<double, std::string>> selectTimes(const std::string& caseDir, const TimeSelection& sel)
{
    const auto times = listTimes(caseDir);
    if (times.empty())
        throw FatalError("No time directories", "case directory '" + caseDir + "' has no time folder holding " +
                                                    stateFileName + " (run blockParticles and the solver first)",
                         SourceLocation{caseDir});
    if (sel.selectsAll()) return times;
    std::vector<char> chosen(times.size(), 0);
    if (sel.latestTime) chosen.back() = 1;
    for (const auto& item : sel.items)
    {
        if (item.single)
        {
            std::size_t best = 0;
            for (std::size_t k = 1; k < times.size(); ++k)
                if (std::fabs(times[k].first - item.lower) < std::fabs(times[best].first - item.lower)) best = k;
            chosen[best] = 1;
        }
        else
            for (std::size_t k = 0; k < times.size(); ++k)
                if (inRange(item, times[k].first)) chosen[k] = 1;
    }
    std::vector<std::pair<double, std::string>> out;
    for (std::size_t k = 0; k < times.size(); ++k)
        if (chosen[k]) out.push_back(times[k]);
    if (out.empty())
    {
        std::string names;
        for (const auto& t : times) names += " " + t.second;
        throw FatalError("No times selected", "the -time selection matches none of the times of case '" +
                                                  caseDir + "':" + names,
                         SourceLocation{caseDir});
    }
    return out;
}
}
