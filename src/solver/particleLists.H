// Lists of particle indices selected by a flag (stream compaction on the
// backend): the passes of one phase run over such a list, so threads share
// equal work and unselected particles cost nothing.
#pragma once
#include "sphCore/deviceArray.H"
#include "sphCore/neighbourGrid.H"

namespace sph
{
namespace particleLists
{
// list[offset[i]] = i where flag[i] (offset: exclusive scan of flag)
struct Compact
{
    const CellIndex *flag, *offset;
    CellIndex* list;
    SPH_HD void operator()(std::size_t i) const
    {
        if (flag[i]) list[offset[i]] = CellIndex(i);
    }
};
}

// The indices i with flag[i] != 0, in order, into list (resized to flag's
// size); offsets is scratch of the same size. Returns their count.
template <class Exec>
std::size_t flaggedIndices(const DeviceArray<CellIndex, Exec>& flag, DeviceArray<CellIndex, Exec>& offsets,
                           DeviceArray<CellIndex, Exec>& list)
{
    const std::size_t n = flag.size();
    list.resize(n);
    offsets.resize(n);
    if (n == 0) return 0;
    Exec::exclusiveScan(flag.data(), offsets.data(), n);
    CellIndex last[2];
    Exec::toHost(&last[0], offsets.data() + n - 1, 1);
    Exec::toHost(&last[1], flag.data() + n - 1, 1);
    Exec::forEach(n, particleLists::Compact{flag.data(), offsets.data(), list.data()});
    return std::size_t(last[0]) + std::size_t(last[1]);
}
}
