// Cell-linked neighbour search with particles sorted by cell.
//
// The grid is a lattice over a fixed box (the case's domain) of cubic cells
// of edge >= support / reach
// (support: the kernel support 2h; reach: cells per support, 1 to 3), so
// every neighbour of a particle lies within `reach` cells of its own in each
// direction: 27 cells for reach 1, 125 for reach 2. Smaller cells mean fewer
// candidates to test: the searched block of (2 reach + 1)^3 cells is 6.4
// times the support sphere's volume for reach 1, 3.7 for reach 2 and 3.0 for
// reach 3, but there are more cells, and rows, to visit (docs/performance.md
// has the measured trade).
//
// Only the window of that lattice that holds the particles has cell storage:
// build() finds the particles' bounding box (one small reduction), takes the
// cells that cover it, computes each particle's cell, sorts (cell, index)
// pairs with the backend's sort, and returns the permutation that the caller applies to
// every particle field. Given a kind per particle, the particles of one
// (leading) kind come first, sorted by cell, then the others, sorted by
// cell: the sort key is c for a leading particle of cell c and
// cellCount() + c for any other. cellStart then holds, for every key k, the
// first sorted particle of a key >= k (2 cellCount() + 1 entries, CSR
// style), so the leading particles of cells a..b are the contiguous range
// [cellStart[a], cellStart[b + 1]) and the others
// [cellStart[m + a], cellStart[m + b + 1]), m = cellCount().
// forEachNeighbour() visits both ranges of every run of cells,
// forEachLeadingNeighbour() the first only (the solver's leading kind is the
// water: a wall particle's extrapolation reads only the water around it, and
// skips the wall layers beside it without testing their distance). Both are
// device-callable.
//
// Periodic axes: along an axis of the PeriodicAxes mask the box's extent is
// the period P (it must exceed the support). The window always spans the
// whole period, cut into whole cells of edge P / floor(P / edge) >= edge,
// and the cells within reach of a particle wrap around: a run of cells past
// a face continues from the opposite one, its particles seen at x_j + k P
// (their periodic images). Every image within the support is visited, also
// when the period is under twice the support. Positions must lie in the
// period (the solver wraps the water each step, sphEngine.H).
#pragma once
#include "deviceArray.H"
#include "fatalError.H"
#include "hostDevice.H"
#include "minimumImage.H"
#include "vec3.H"
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace sph
{
using CellIndex = std::uint32_t;

// One axis of the grid's window: n cells from origin, of edge
// 1 / inverseCellSize. On a periodic axis (period > 0) the window is the
// whole period [origin, origin + period) and the cells wrap around.
struct GridAxis
{
    real origin;
    real inverseCellSize;
    real period;  // 0: a bounded axis
    int n;

    SPH_HD int cellOf(real v) const
    {
        const int c = int(floor((v - origin) * inverseCellSize));
        return c < 0 ? 0 : (c >= n ? n - 1 : c);
    }
};

// A run of cells along one axis, contiguous in storage (wrapped indices
// first..last), whose particles are seen at their position + shift (the
// periodic image; 0 on a bounded axis).
struct CellSpan
{
    int first, last;
    real shift;
};

// What a kernel needs to walk the grid (plain pointers, copied by value).
struct GridView
{
    GridAxis axis[3];
    int reach;                   // cells each side that hold the neighbours
    CellIndex cells;             // cells of the window: the key of the others' cell 0
    const CellIndex* cellStart;  // 2 cells + 1 entries: first sorted particle of a key >= k

    SPH_HD CellIndex cellOf(real x, real y, real z) const
    {
        return CellIndex((axis[2].cellOf(z) * axis[1].n + axis[1].cellOf(y)) * axis[0].n + axis[0].cellOf(x));
    }
    // the unwrapped cells a..b within reach of cell c along axis k
    SPH_HD int lowest(int k, int c) const { return axis[k].period > 0 || c - reach > 0 ? c - reach : 0; }
    SPH_HD int highest(int k, int c) const
    {
        return axis[k].period > 0 || c + reach < axis[k].n ? c + reach : axis[k].n - 1;
    }
    // the longest run of cells from unwrapped cell a (at most to b) that is
    // contiguous in storage
    SPH_HD CellSpan span(int k, int a, int b) const
    {
        const GridAxis& g = axis[k];
        if (!(g.period > 0)) return {a, b, real(0)};
        const int wraps = a >= 0 ? a / g.n : -((-a + g.n - 1) / g.n);
        const int first = a - wraps * g.n;
        const int last = b - a < g.n - 1 - first ? first + (b - a) : g.n - 1;
        return {first, last, real(wraps) * g.period};
    }
};

// Calls row(firstCell, lastCell, shift) for every run of cells, contiguous in
// storage, within the grid's reach of the cell of (xi, yi, zi); shift is the
// periodic image offset (added to the run's particle positions).
template <class RowVisitor>
SPH_HD SPH_INLINE void forEachCellRowAround(const GridView& g, real xi, real yi, real zi, RowVisitor& row)
{
    const int c[3] = {g.axis[0].cellOf(xi), g.axis[1].cellOf(yi), g.axis[2].cellOf(zi)};
    for (int az = g.lowest(2, c[2]), bz = g.highest(2, c[2]); az <= bz;)
    {
        const CellSpan sz = g.span(2, az, bz);
        for (int kz = sz.first; kz <= sz.last; ++kz)
            for (int ay = g.lowest(1, c[1]), by = g.highest(1, c[1]); ay <= by;)
            {
                const CellSpan sy = g.span(1, ay, by);
                for (int ky = sy.first; ky <= sy.last; ++ky)
                {
                    const CellIndex rowBase = CellIndex((kz * g.axis[1].n + ky) * g.axis[0].n);
                    for (int ax = g.lowest(0, c[0]), bx = g.highest(0, c[0]); ax <= bx;)
                    {
                        const CellSpan sx = g.span(0, ax, bx);
                        row(rowBase + CellIndex(sx.first), rowBase + CellIndex(sx.last), Vec3(sx.shift, sy.shift, sz.shift));
                        ax += sx.last - sx.first + 1;
                    }
                }
                ay += sy.last - sy.first + 1;
            }
        az += sz.last - sz.first + 1;
    }
}

namespace gridDetail
{
// the candidates of a run of cells: the leading particles of its cells, then
// (unless LeadingOnly) the others
template <class Visitor, bool LeadingOnly>
struct NeighbourRow
{
    const real *px, *py, *pz;
    std::size_t i;
    real xi, yi, zi, r2max;
    const GridView& g;
    Visitor& visit;
    SPH_HD void operator()(CellIndex firstCell, CellIndex lastCell, const Vec3& shift)
    {
        // the cells of a run are contiguous in each part of the sorted order
        scan(g.cellStart[firstCell], g.cellStart[lastCell + 1], shift);
        if constexpr (!LeadingOnly)
            scan(g.cellStart[g.cells + firstCell], g.cellStart[g.cells + lastCell + 1], shift);
    }
    SPH_HD SPH_INLINE void scan(CellIndex begin, CellIndex end, const Vec3& shift)
    {
        // The loop works on local copies, which the visitor's stores cannot
        // alias: they stay in registers instead of being reloaded for every
        // candidate.
        const real *__restrict__ x = px, *__restrict__ y = py, *__restrict__ z = pz;
        const real x0 = xi, y0 = yi, z0 = zi, sx = shift.x, sy = shift.y, sz = shift.z, r2cut = r2max;
        const CellIndex self = CellIndex(i);
        for (CellIndex j = begin; j < end; ++j)
        {
            const real dx = x0 - (x[j] + sx), dy = y0 - (y[j] + sy), dz = z0 - (z[j] + sz);
            const real r2 = dx * dx + dy * dy + dz * dz;
            // j == i: its own periodic images lie beyond the support (period > support)
            if (r2 < r2cut && j != self) visit(std::size_t(j), dx, dy, dz, r2);
        }
    }
};
}

// Calls visit(j, dx, dy, dz, r2) for every particle j != i within 'radius' of
// particle i, where (dx,dy,dz) = x_i - x_j and r2 = |x_i - x_j|^2 (on a
// periodic axis x_j is the nearest image, or each image within the radius
// when the period is under twice the radius); radius must not exceed the
// grid's support.
template <class Visitor>
SPH_HD SPH_INLINE void forEachNeighbour(const GridView& g, const real* px, const real* py, const real* pz,
                                        std::size_t i, real radius, Visitor& visit)
{
    gridDetail::NeighbourRow<Visitor, false> row{px, py, pz, i, px[i], py[i], pz[i], radius * radius, g, visit};
    forEachCellRowAround(g, px[i], py[i], pz[i], row);
}

// The same for the neighbours of the leading kind only (NeighbourGrid::build)
template <class Visitor>
SPH_HD SPH_INLINE void forEachLeadingNeighbour(const GridView& g, const real* px, const real* py, const real* pz,
                                               std::size_t i, real radius, Visitor& visit)
{
    gridDetail::NeighbourRow<Visitor, true> row{px, py, pz, i, px[i], py[i], pz[i], radius * radius, g, visit};
    forEachCellRowAround(g, px[i], py[i], pz[i], row);
}

// marks[c] = 1 if cell c holds a particle of the leading kind
struct MarkLeadingCells
{
    GridView grid;
    std::uint8_t* marks;
    SPH_HD void operator()(std::size_t c) const
    {
        marks[c] = grid.cellStart[c + 1] > grid.cellStart[c];
    }
};

// to[c] = 1 if a cell within the grid's reach of cell c along axis k
// (wrapped on a periodic axis, clipped at the window's faces on a bounded
// one) has from = 1; a forEach over the cells. Applied along x, y and z in
// turn (three passes, from and to alternating), it marks every cell whose
// block of forEachCellRowAround holds a marked cell: a particle's question
// "is any marked cell within reach?" becomes one read of its own cell's
// mark, at 3 (2 reach + 1) reads a cell instead of (2 reach + 1)^3 a particle.
struct SpreadCellMarks
{
    GridView grid;
    int k;
    const std::uint8_t* from;
    std::uint8_t* to;
    SPH_HD void operator()(std::size_t c) const
    {
        const std::size_t nx = std::size_t(grid.axis[0].n), ny = std::size_t(grid.axis[1].n);
        const std::size_t stride = k == 0 ? 1 : (k == 1 ? nx : nx * ny);
        const int n = grid.axis[k].n, ck = int((c / stride) % std::size_t(n));
        const std::size_t rowStart = c - std::size_t(ck) * stride;
        std::uint8_t found = 0;
        for (int a = grid.lowest(k, ck), b = grid.highest(k, ck); a <= b && !found; ++a)
        {
            int w = a;  // the stored cell of unwrapped cell a (a itself on a bounded axis)
            while (w < 0) w += n;
            while (w >= n) w -= n;
            found = from[rowStart + std::size_t(w) * stride];
        }
        to[c] = found;
    }
};

namespace gridDetail
{
struct Bounds
{
    real lo[3], hi[3];
    // the identity of MergeBounds (made on the host: it reads no particle,
    // whose positions may live in device memory)
    static Bounds empty()
    {
        const real big = std::numeric_limits<real>::max();
        return {{big, big, big}, {-big, -big, -big}};
    }
};

struct PositionBounds
{
    const real *x, *y, *z;
    SPH_HD Bounds operator()(std::size_t i) const { return {{x[i], y[i], z[i]}, {x[i], y[i], z[i]}}; }
};

struct MergeBounds
{
    SPH_HD Bounds operator()(const Bounds& a, const Bounds& b) const
    {
        Bounds r;
        for (int k = 0; k < 3; ++k)
        {
            r.lo[k] = a.lo[k] < b.lo[k] ? a.lo[k] : b.lo[k];
            r.hi[k] = a.hi[k] > b.hi[k] ? a.hi[k] : b.hi[k];
        }
        return r;
    }
};

struct ComputeCellKeys
{
    GridView g;
    const real *x, *y, *z;
    const std::int8_t* kind;  // nullptr: every particle is of the leading kind
    std::int8_t leadingKind;
    CellIndex* keys;
    CellIndex* order;
    SPH_HD void operator()(std::size_t i) const
    {
        keys[i] = g.cellOf(x[i], y[i], z[i]) + (kind && kind[i] != leadingKind ? g.cells : CellIndex(0));
        order[i] = CellIndex(i);
    }
};

// cellStart[k] = the first sorted particle whose key is >= k (binary
// search in the sorted keys, one key a thread: the work of a thread is
// bounded also where many keys in a row are empty, as above the water; k =
// 2 cellCount gives n)
struct FindCellStarts
{
    const CellIndex* keys;
    std::size_t n;
    CellIndex* cellStart;
    SPH_HD void operator()(std::size_t k) const
    {
        std::size_t lo = 0, hi = n;
        while (lo < hi)
        {
            const std::size_t mid = lo + (hi - lo) / 2;
            if (keys[mid] < CellIndex(k)) lo = mid + 1; else hi = mid;
        }
        cellStart[k] = CellIndex(lo);
    }
};
}

// Bit k of a PeriodicAxes mask: axis k (x, y, z) is periodic.
using PeriodicAxes = unsigned;

template <class Exec>
class NeighbourGrid
{
public:
    // The lattice over the box [lo, hi] of cells of edge >= support / reach:
    // the neighbours within `support` lie within `reach` cells (1 to 3). On
    // an axis of `periodic` the box's extent is the period: it must exceed
    // the support, and it is cut into whole cells.
    NeighbourGrid(Vec3 lo, Vec3 hi, real support, int reach = 1, PeriodicAxes periodic = 0)
    {
        if (!(support > 0)) throw FatalError("Bad neighbour grid", "the support radius must be > 0");
        if (reach < 1 || reach > maxReach)
            throw FatalError("Bad neighbour grid", "cells per support must be 1 to " + std::to_string(maxReach) +
                             ", not " + std::to_string(reach));
        // a little over support / reach, so that rounding in the cell of a
        // position never puts a pair closer than the support more than
        // `reach` cells apart
        edge_ = support / real(reach) * real(1 + 1e-4);
        const real low[3] = {lo.x, lo.y, lo.z}, ext[3] = {hi.x - lo.x, hi.y - lo.y, hi.z - lo.z};
        double total = 1;
        for (int k = 0; k < 3; ++k)
        {
            GridAxis& a = view_.axis[k];
            a.origin = lo_[k] = low[k];
            const double cells = std::floor(double(ext[k]) / double(edge_));
            if (periodic & (1u << k))
            {
                if (!(ext[k] > support))
                    throw FatalError("Bad neighbour grid", std::string("the period along ") + "xyz"[k] + " (" +
                                     std::to_string(ext[k]) + " m) must exceed the kernel support 2h = " +
                                     std::to_string(support) + " m");
                // whole cells of edge >= edge_ over the period
                a.period = ext[k];
                a.n = cells < 1 ? 1 : int(cells);
                a.inverseCellSize = real(a.n) / ext[k];
            }
            else
            {
                a.period = 0;
                a.inverseCellSize = real(1) / edge_;
                lattice_[k] = std::max(1, int(std::ceil(double(ext[k]) / double(edge_))));
            }
            total *= a.period > 0 ? a.n : lattice_[k];
        }
        if (total > 2.0e9)  // two sort keys a cell (leading, other) in 32 bits
            throw FatalError("Bad neighbour grid", "the domain holds " + std::to_string(total) +
                             " neighbour-grid cells; make the domain smaller or use fewer cellsPerSupport");
        view_.reach = reach;
    }

    static constexpr int maxReach = 3;

    // Sorts particles by cell, those with kind[i] == leadingKind before all
    // others (all of them leading without kinds). On return
    // order[k] is the old index of the particle that goes to position k; the
    // caller gathers every field with it. Keys stay sorted so the ranges are
    // valid once the fields are gathered.
    const CellIndex* build(const real* x, const real* y, const real* z, std::size_t n,
                           const std::int8_t* kind = nullptr, std::int8_t leadingKind = 0)
    {
        fitWindow(x, y, z, n);
        keys_.resize(n);
        order_.resize(n);
        Exec::forEach(n, gridDetail::ComputeCellKeys{view_, x, y, z, kind, leadingKind, keys_.data(), order_.data()});
        Exec::sortByKey(keys_.data(), order_.data(), n);
        Exec::forEach(2 * cellCount_ + 1, gridDetail::FindCellStarts{keys_.data(), n, cellStart_.data()});
        return order_.data();
    }

    // marks[c] = 1 if cell c holds a particle of the leading kind (cellCount() entries)
    void markLeadingCells(std::uint8_t* marks) const { Exec::forEach(cellCount_, MarkLeadingCells{view_, marks}); }

    // spread[c] = 1 if a cell within reach of cell c (the block that
    // forEachCellRowAround visits) has marks = 1; all three of cellCount()
    // entries, scratch overwritten (SpreadCellMarks along x, y, z)
    void spreadCellMarks(const std::uint8_t* marks, std::uint8_t* scratch, std::uint8_t* spread) const
    {
        Exec::forEach(cellCount_, SpreadCellMarks{view_, 0, marks, spread});
        Exec::forEach(cellCount_, SpreadCellMarks{view_, 1, spread, scratch});
        Exec::forEach(cellCount_, SpreadCellMarks{view_, 2, scratch, spread});
    }

    const GridView& view() const { return view_; }
    real cellSize() const { return edge_; }
    // the periods of the periodic axes, for pair separations taken from positions
    MinimumImage minimumImage() const
    {
        return {{view_.axis[0].period, view_.axis[1].period, view_.axis[2].period}};
    }
    std::size_t cellCount() const { return cellCount_; }  // of the current window
    std::size_t deviceBytes() const { return cellStart_.bytes() + keys_.bytes() + order_.bytes(); }

private:
    // the window: on a bounded axis the lattice cells that cover the
    // particles' bounding box (clamped to the lattice; particles outside it
    // are clamped into its edge cells), on a periodic axis the whole period
    void fitWindow(const real* x, const real* y, const real* z, std::size_t n)
    {
        int first[3] = {0, 0, 0}, count[3] = {1, 1, 1};
        if (n > 0)
        {
            const gridDetail::Bounds b = Exec::transformReduce(n, gridDetail::PositionBounds{x, y, z},
                                                               gridDetail::Bounds::empty(), gridDetail::MergeBounds{});
            for (int k = 0; k < 3; ++k)
            {
                if (view_.axis[k].period > 0) continue;
                const auto cellOf = [&](real v) {
                    const double c = std::floor(double(v - lo_[k]) / double(edge_));
                    return c < 0 ? 0 : (c >= lattice_[k] ? lattice_[k] - 1 : int(c));
                };
                first[k] = cellOf(b.lo[k]);
                count[k] = cellOf(b.hi[k]) - first[k] + 1;
            }
        }
        cellCount_ = 1;
        for (int k = 0; k < 3; ++k)
        {
            GridAxis& a = view_.axis[k];
            if (!(a.period > 0))
            {
                a.origin = lo_[k] + real(first[k]) * edge_;
                a.n = count[k];
            }
            cellCount_ *= std::size_t(a.n);
        }
        view_.cells = CellIndex(cellCount_);
        cellStart_.growTo(2 * cellCount_ + 1);
        view_.cellStart = cellStart_.data();
    }

    GridView view_{};
    real edge_ = 0;
    real lo_[3] = {0, 0, 0};
    int lattice_[3] = {1, 1, 1};
    std::size_t cellCount_ = 0;
    DeviceArray<CellIndex, Exec> cellStart_, keys_, order_;
};
}
