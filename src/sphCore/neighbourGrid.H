// Cell-linked neighbour search with particles sorted by cell.
//
// The grid covers a fixed box with cubic cells of edge >= the kernel support
// (2h), so every neighbour of a particle lies in its own or one of the 26
// adjacent cells. build() computes each particle's cell, sorts (cell, index)
// pairs with the backend's sort, and returns the permutation that the caller
// applies to every particle field; cellStart/cellEnd then give the contiguous
// range of each cell. forEachNeighbour() is device-callable.
#pragma once
#include "deviceArray.H"
#include "fatalError.H"
#include "hostDevice.H"
#include "vec3.H"
#include <cmath>
#include <cstdint>
#include <string>

namespace sph
{
using CellIndex = std::uint32_t;
inline constexpr CellIndex emptyCell = 0xffffffffu;

// What a kernel needs to walk the grid (plain pointers, copied by value).
struct GridView
{
    real originX, originY, originZ;
    real inverseCellSize;
    int nx, ny, nz;
    const CellIndex* cellStart;  // first sorted particle of a cell (emptyCell if none)
    const CellIndex* cellEnd;    // one past the last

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
// particle i, where (dx,dy,dz) = x_i - x_j and r2 = |x_i - x_j|^2.
template <class Visitor>
SPH_HD SPH_INLINE void forEachNeighbour(const GridView& g, const real* px, const real* py, const real* pz,
                                        std::size_t i, real radius, Visitor& visit)
{
    const real xi = px[i], yi = py[i], zi = pz[i];
    const real r2max = radius * radius;
    const int cx = g.clampCoord(xi, g.originX, g.nx);
    const int cy = g.clampCoord(yi, g.originY, g.ny);
    const int cz = g.clampCoord(zi, g.originZ, g.nz);
    for (int kz = cz - 1; kz <= cz + 1; ++kz)
    {
        if (kz < 0 || kz >= g.nz) continue;
        for (int ky = cy - 1; ky <= cy + 1; ++ky)
        {
            if (ky < 0 || ky >= g.ny) continue;
            const int rowBase = (kz * g.ny + ky) * g.nx;
            const int kx0 = cx > 0 ? cx - 1 : 0, kx1 = cx + 1 < g.nx ? cx + 1 : g.nx - 1;
            // cells kx0..kx1 of one row are contiguous in sorted order
            CellIndex begin = emptyCell, end = 0;
            for (int kx = kx0; kx <= kx1; ++kx)
            {
                const CellIndex s = g.cellStart[rowBase + kx];
                if (s == emptyCell) continue;
                if (begin == emptyCell) begin = s;
                end = g.cellEnd[rowBase + kx];
            }
            if (begin == emptyCell) continue;
            for (CellIndex j = begin; j < end; ++j)
            {
                if (j == i) continue;
                const real dx = xi - px[j], dy = yi - py[j], dz = zi - pz[j];
                const real r2 = dx * dx + dy * dy + dz * dz;
                if (r2 < r2max) visit(std::size_t(j), dx, dy, dz, r2);
            }
        }
    }
}

namespace gridDetail
{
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

struct FindCellRanges
{
    const CellIndex* keys;
    std::size_t n;
    CellIndex* cellStart;
    CellIndex* cellEnd;
    SPH_HD void operator()(std::size_t i) const
    {
        const CellIndex k = keys[i];
        if (i == 0 || keys[i - 1] != k) cellStart[k] = CellIndex(i);
        if (i + 1 == n || keys[i + 1] != k) cellEnd[k] = CellIndex(i + 1);
    }
};
}

template <class Exec>
class NeighbourGrid
{
public:
    // Box [lo, hi] covered by cells of edge >= cellSize.
    NeighbourGrid(Vec3 lo, Vec3 hi, real cellSize)
    {
        if (!(cellSize > 0)) throw FatalError("Bad neighbour grid", "cell size must be > 0");
        const real ext[3] = {hi.x - lo.x, hi.y - lo.y, hi.z - lo.z};
        int n[3];
        for (int k = 0; k < 3; ++k)
        {
            const double cells = std::floor(double(ext[k]) / double(cellSize));
            n[k] = cells < 1 ? 1 : int(cells);
        }
        const double total = double(n[0]) * n[1] * n[2];
        if (total > 4.0e9)
            throw FatalError("Bad neighbour grid", "the domain holds " + std::to_string(total) +
                             " cells of the kernel support; make the domain smaller");
        view_.originX = lo.x; view_.originY = lo.y; view_.originZ = lo.z;
        view_.nx = n[0]; view_.ny = n[1]; view_.nz = n[2];
        // cells may be a little larger than cellSize so that they tile the box exactly
        real edge = ext[0] / n[0];
        if (ext[1] / n[1] > edge) edge = ext[1] / n[1];
        if (ext[2] / n[2] > edge) edge = ext[2] / n[2];
        if (edge < cellSize) edge = cellSize;
        view_.inverseCellSize = real(1) / edge;
        cellSize_ = edge;
        cellStart_.resize(std::size_t(total));
        cellEnd_.resize(std::size_t(total));
        view_.cellStart = cellStart_.data();
        view_.cellEnd = cellEnd_.data();
    }

    // Sorts particles by cell. On return order[k] is the old index of the
    // particle that goes to position k; the caller gathers every field with it.
    // Keys stay sorted so the ranges are valid once the fields are gathered.
    const CellIndex* build(const real* x, const real* y, const real* z, std::size_t n)
    {
        keys_.resize(n);
        order_.resize(n);
        Exec::forEach(n, gridDetail::ComputeCellKeys{view_, x, y, z, keys_.data(), order_.data()});
        Exec::sortByKey(keys_.data(), order_.data(), n);
        Exec::fill(cellStart_.data(), cellStart_.size(), emptyCell);
        Exec::forEach(n, gridDetail::FindCellRanges{keys_.data(), n, cellStart_.data(), cellEnd_.data()});
        return order_.data();
    }

    const GridView& view() const { return view_; }
    real cellSize() const { return cellSize_; }
    std::size_t cellCount() const { return cellStart_.size(); }
    std::size_t deviceBytes() const
    {
        return cellStart_.bytes() + cellEnd_.bytes() + keys_.bytes() + order_.bytes();
    }

private:
    GridView view_{};
    real cellSize_ = 0;
    DeviceArray<CellIndex, Exec> cellStart_, cellEnd_, keys_, order_;
};
}
