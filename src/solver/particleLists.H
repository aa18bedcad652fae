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
// list[offset[i]] = i where particle i was flagged (offset: the exclusive
// scan of the flags, n + 1 entries, so flag i is offset[i + 1] - offset[i])
struct Compact
{
    const CellIndex* offset;
    CellIndex* list;
    SPH_HD void operator()(std::size_t i) const
    {
        if (offset[i + 1] != offset[i]) list[offset[i]] = CellIndex(i);
    }
};
}

// The indices i < n with flag[i] != 0 (each 0 or 1), in order, into list.
// flag holds n + 1 entries (the last is set to 0 here) and is replaced by
// its exclusive scan (in place: no second array). list grows when it is too
// short (DeviceArray::growTo) and never shrinks; returns the count.
template <class Exec>
std::size_t flaggedIndices(DeviceArray<CellIndex, Exec>& flag, std::size_t n, DeviceArray<CellIndex, Exec>& list)
{
    if (n == 0) return 0;
    Exec::fill(flag.data() + n, 1, CellIndex(0));
    Exec::exclusiveScan(flag.data(), flag.data(), n + 1);
    CellIndex count = 0;
    Exec::toHost(&count, flag.data() + n, 1);
    list.growTo(count);
    Exec::forEach(n, particleLists::Compact{flag.data(), list.data()});
    return count;
}
}
