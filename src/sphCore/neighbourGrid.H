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
// every particle field; cellStart then holds, for every cell c of the
// window, the first sorted particle of a cell >= c (cellCount() + 1
// entries, CSR style), so
// the particles of cells a..b are the contiguous range
// [cellStart[a], cellStart[b + 1]). forEachNeighbour() is device-callable.
#pragma once
#include "deviceArray.H"
#include "fatalError.H"
#include "hostDevice.H"
#include "vec3.H"
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace sph
{
using CellIndex = std::uint32_t;

// What a kernel needs to walk the grid (plain pointers, copied by value).
struct GridView
{
    real originX, originY, originZ;
    real inverseCellSize;
    int nx, ny, nz;
    int reach;                   // cells each side that hold the neighbours
    const CellIndex* cellStart;  // cellCount + 1 entries: first sorted particle of a cell >= c

    SPH_HD int clampCoord(real v, real origin, int n) const
    {
        int c = int(floor((v - origin) * inverseCellSize));
        return c < 0 ? 0 : (c >= n ? n - 1 : c);
    }
    SPH_HD CellIndex cellOf(real x, real y, real z) const
    {
        const int cx = clampCoord(x, originX, nx), cy = clampCoord(y, originY, ny), cz = clampCoord(z, originZ, nz);
        return CellIndex((cz * ny + cy) * nx + cx);
    }
};

// Calls visit(j, dx, dy, dz, r2) for every particle j != i within 'radius' of
// particle i, where (dx,dy,dz) = x_i - x_j and r2 = |x_i - x_j|^2; radius
// must not exceed the grid's support.
template <class Visitor>
SPH_HD SPH_INLINE void forEachNeighbour(const GridView& g, const real* px, const real* py, const real* pz,
                                        std::size_t i, real radius, Visitor& visit)
{
    const real xi = px[i], yi = py[i], zi = pz[i];
    const real r2max = radius * radius;
    const int cx = g.clampCoord(xi, g.originX, g.nx);
    const int cy = g.clampCoord(yi, g.originY, g.ny);
    const int cz = g.clampCoord(zi, g.originZ, g.nz);
    const int r = g.reach;
    const int kx0 = cx - r > 0 ? cx - r : 0, kx1 = cx + r < g.nx ? cx + r : g.nx - 1;
    const int kz0 = cz - r > 0 ? cz - r : 0, kz1 = cz + r < g.nz ? cz + r : g.nz - 1;
    const int ky0 = cy - r > 0 ? cy - r : 0, ky1 = cy + r < g.ny ? cy + r : g.ny - 1;
    for (int kz = kz0; kz <= kz1; ++kz)
        for (int ky = ky0; ky <= ky1; ++ky)
        {
            // cells kx0..kx1 of one row are contiguous in sorted order
            const int rowBase = (kz * g.ny + ky) * g.nx;
            const CellIndex end = g.cellStart[rowBase + kx1 + 1];
            for (CellIndex j = g.cellStart[rowBase + kx0]; j < end; ++j)
            {
                if (j == i) continue;
                const real dx = xi - px[j], dy = yi - py[j], dz = zi - pz[j];
                const real r2 = dx * dx + dy * dy + dz * dz;
                if (r2 < r2max) visit(std::size_t(j), dx, dy, dz, r2);
            }
        }
}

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
    CellIndex* keys;
    CellIndex* order;
    SPH_HD void operator()(std::size_t i) const
    {
        keys[i] = g.cellOf(x[i], y[i], z[i]);
        order[i] = CellIndex(i);
    }
};

// cellStart[c] = the first sorted particle whose cell is >= c (binary
// search in the sorted keys; c = cellCount gives n)
struct FindCellStarts
{
    const CellIndex* keys;
    std::size_t n;
    CellIndex* cellStart;
    SPH_HD void operator()(std::size_t c) const
    {
        std::size_t lo = 0, hi = n;
        while (lo < hi)
        {
            const std::size_t mid = lo + (hi - lo) / 2;
            if (keys[mid] < CellIndex(c)) lo = mid + 1; else hi = mid;
        }
        cellStart[c] = CellIndex(lo);
    }
};
}

template <class Exec>
class NeighbourGrid
{
public:
    // The lattice over the box [lo, hi] of cells of edge >= support / reach:
    // the neighbours within `support` lie within `reach` cells (1 to 3).
    NeighbourGrid(Vec3 lo, Vec3 hi, real support, int reach = 1)
    {
        if (!(support > 0)) throw FatalError("Bad neighbour grid", "the support radius must be > 0");
        if (reach < 1 || reach > maxReach)
            throw FatalError("Bad neighbour grid", "cells per support must be 1 to " + std::to_string(maxReach) +
                             ", not " + std::to_string(reach));
        // a little over support / reach, so that rounding in the cell of a
        // position never puts a pair closer than the support more than
        // `reach` cells apart
        edge_ = support / real(reach) * real(1 + 1e-4);
        const real ext[3] = {hi.x - lo.x, hi.y - lo.y, hi.z - lo.z};
        double total = 1;
        for (int k = 0; k < 3; ++k)
        {
            const double cells = std::ceil(double(ext[k]) / double(edge_));
            lattice_[k] = cells < 1 ? 1 : int(cells);
            total *= lattice_[k];
        }
        if (total > 4.0e9)
            throw FatalError("Bad neighbour grid", "the domain holds " + std::to_string(total) +
                             " neighbour-grid cells; make the domain smaller or use fewer cellsPerSupport");
        lo_[0] = lo.x; lo_[1] = lo.y; lo_[2] = lo.z;
        view_.reach = reach;
        view_.inverseCellSize = real(1) / edge_;
    }

    static constexpr int maxReach = 3;

    // Sorts particles by cell. On return order[k] is the old index of the
    // particle that goes to position k; the caller gathers every field with it.
    // Keys stay sorted so the ranges are valid once the fields are gathered.
    const CellIndex* build(const real* x, const real* y, const real* z, std::size_t n)
    {
        fitWindow(x, y, z, n);
        keys_.resize(n);
        order_.resize(n);
        Exec::forEach(n, gridDetail::ComputeCellKeys{view_, x, y, z, keys_.data(), order_.data()});
        Exec::sortByKey(keys_.data(), order_.data(), n);
        Exec::forEach(cellCount_ + 1, gridDetail::FindCellStarts{keys_.data(), n, cellStart_.data()});
        return order_.data();
    }

    const GridView& view() const { return view_; }
    real cellSize() const { return edge_; }
    std::size_t cellCount() const { return cellCount_; }  // of the current window
    std::size_t deviceBytes() const { return cellStart_.bytes() + keys_.bytes() + order_.bytes(); }

private:
    // the window: the lattice cells that cover the particles' bounding box
    // (clamped to the lattice; particles outside it are clamped into its
    // edge cells)
    void fitWindow(const real* x, const real* y, const real* z, std::size_t n)
    {
        int first[3] = {0, 0, 0}, count[3] = {1, 1, 1};
        if (n > 0)
        {
            const gridDetail::Bounds b = Exec::transformReduce(n, gridDetail::PositionBounds{x, y, z},
                                                               gridDetail::Bounds::empty(), gridDetail::MergeBounds{});
            for (int k = 0; k < 3; ++k)
            {
                const auto cellOf = [&](real v) {
                    const double c = std::floor(double(v - lo_[k]) / double(edge_));
                    return c < 0 ? 0 : (c >= lattice_[k] ? lattice_[k] - 1 : int(c));
                };
                first[k] = cellOf(b.lo[k]);
                count[k] = cellOf(b.hi[k]) - first[k] + 1;
            }
        }
        view_.originX = lo_[0] + real(first[0]) * edge_;
        view_.originY = lo_[1] + real(first[1]) * edge_;
        view_.originZ = lo_[2] + real(first[2]) * edge_;
        view_.nx = count[0]; view_.ny = count[1]; view_.nz = count[2];
        cellCount_ = std::size_t(count[0]) * std::size_t(count[1]) * std::size_t(count[2]);
        cellStart_.growTo(cellCount_ + 1);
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
