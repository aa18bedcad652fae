// Which written times a post-processing tool reads, OpenFOAM's timeSelector:
//   (nothing)         every time folder of the case
//   -latestTime       the last one
//   -time LIST        LIST of comma- or space-separated items, each
//                       a:b   times with a <= t <= b
//                       a:    times t >= a
//                       :b    times t <= b
//                       v     the time closest to v (as OpenFOAM does)
// -time and -latestTime together select the union. The selected times are
// returned in time order; an empty selection is an error listing the times
// the case has.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace sph
{
struct TimeSelection
{
    struct Item
    {
        bool single = false;  // a single value v (closest time), else a range
        double lower = 0, upper = 0;
        bool hasLower = false, hasUpper = false;
    };
    std::vector<Item> items;  // from -time
    bool latestTime = false;  // -latestTime

    bool selectsAll() const { return items.empty() && !latestTime; }
};

// Parses the argument of -time; FatalError naming the bad item.
TimeSelection parseTimeSelection(const std::string& timeArgument, bool latestTime = false);

// The selected (time, folder name) pairs of listTimes(caseDir), in time order.
// FatalError if the case has no time folder or the selection is empty.
std::vector<std::pair<double, std::string>> selectTimes(const std::string& caseDir,
                                                        const TimeSelection& selection);
}
