// Neighbour search against brute force, written once for any backend:
// included by the CPU test (HostExec) and the GPU test (CudaExec).
#pragma once
#include "sphCore/deviceFields.H"
#include "sphCore/neighbourGrid.H"
#include <cstdint>
#include <random>
#include <type_traits>
#include <vector>

namespace sph::test
{
struct NeighbourResult
{
    std::vector<std::int64_t> count;   // neighbours of each particle, indexed by id
    std::vector<std::int64_t> idSum;   // sum of neighbour ids
    std::vector<double> weightSum;     // sum of (radius^2 - r^2) over neighbours
};

// LeadingOnly: forEachLeadingNeighbour (the grid built with the particles' kinds)
template <bool LeadingOnly = false>
struct CountNeighbours
{
    GridView g;
    const real *x, *y, *z;
    const std::int64_t* id;
    real radius;
    std::int64_t *count, *idSum;
    real* weight;
    struct Visit
    {
        const std::int64_t* id;
        real radius2;
        std::int64_t c, s;
        real w;
        SPH_HD void operator()(std::size_t j, real, real, real, real r2)
        {
            ++c;
            s += id[j];
            w += radius2 - r2;
        }
    };
    SPH_HD void operator()(std::size_t i) const
    {
        Visit v{id, radius * radius, 0, 0, 0};
        if constexpr (LeadingOnly) forEachLeadingNeighbour(g, x, y, z, i, radius, v);
        else forEachNeighbour(g, x, y, z, i, radius, v);
        count[i] = v.c;
        idSum[i] = v.s;
        weight[i] = v.w;
    }
};

// kinds > 0: a kind field too, each particle one of 0 .. kinds - 1 at random
inline ParticleFields randomParticles(std::size_t n, double box, unsigned seed, int kinds = 0)
{
    ParticleFields f(n);
    real* p = f.add<real>(fieldName::position, 3);
    std::int64_t* id = f.add<std::int64_t>(fieldName::id);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, box);
    for (std::size_t i = 0; i < 3 * n; ++i) p[i] = real(u(rng));
    for (std::size_t i = 0; i < n; ++i) id[i] = std::int64_t(i);
    if (kinds > 0)
    {
        std::int8_t* kind = f.add<std::int8_t>(fieldName::kind);
        std::uniform_int_distribution<int> k(0, kinds - 1);
        for (std::size_t i = 0; i < n; ++i) kind[i] = std::int8_t(k(rng));
    }
    return f;
}

// every pair within the radius, on a periodic axis (bit k of periodic, the
// period 'box') through each of j's images x_j + s box, s = -1, 0, 1; with
// leadingKind >= 0 only the j of that kind
inline NeighbourResult bruteForce(const ParticleFields& f, double radius, unsigned periodic = 0, double box = 0,
                                  int leadingKind = -1)
{
    const std::size_t n = f.count();
    const real* p = f.get<real>(fieldName::position);
    const std::int8_t* kind = leadingKind >= 0 ? f.get<std::int8_t>(fieldName::kind) : nullptr;
    NeighbourResult r{std::vector<std::int64_t>(n, 0), std::vector<std::int64_t>(n, 0), std::vector<double>(n, 0)};
    const real r2max = real(radius * radius);
    const auto shifts = [&](int k) { return (periodic & (1u << k)) ? 1 : 0; };
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j)
        {
            if (i == j || (kind && kind[j] != leadingKind)) continue;
            for (int sx = -shifts(0); sx <= shifts(0); ++sx)
                for (int sy = -shifts(1); sy <= shifts(1); ++sy)
                    for (int sz = -shifts(2); sz <= shifts(2); ++sz)
                    {
                        // same float arithmetic as the grid walk, so boundary pairs agree
                        const real L = real(box);
                        const real dx = p[i] - (p[j] + real(sx) * L), dy = p[n + i] - (p[n + j] + real(sy) * L),
                                   dz = p[2 * n + i] - (p[2 * n + j] + real(sz) * L);
                        const real r2 = dx * dx + dy * dy + dz * dz;
                        if (r2 < r2max)
                        {
                            ++r.count[i];
                            r.idSum[i] += std::int64_t(j);
                            r.weightSum[i] += double(r2max - r2);
                        }
                    }
        }
    return r;
}

// the grid's answer; with leadingKind >= 0 the grid is built with the
// particles' kinds and searched with forEachLeadingNeighbour
template <class Exec>
NeighbourResult gridSearch(const ParticleFields& host, double box, double radius, int reach = 1,
                           PeriodicAxes periodic = 0, int leadingKind = -1)
{
    DeviceFields<Exec> fields;
    fields.upload(host);
    const std::size_t n = host.count();
    NeighbourGrid<Exec> grid(Vec3(0, 0, 0), Vec3(real(box), real(box), real(box)), real(radius), reach, periodic);
    const CellIndex* order = grid.build(
        fields.template get<real>(fieldName::position, 0), fields.template get<real>(fieldName::position, 1),
        fields.template get<real>(fieldName::position, 2), n,
        leadingKind >= 0 ? fields.template get<std::int8_t>(fieldName::kind) : nullptr, std::int8_t(leadingKind));
    fields.reorder(order);
    DeviceArray<std::int64_t, Exec> count(n), idSum(n);
    DeviceArray<real, Exec> weight(n);
    const auto search = [&](auto leadingOnly) {
        Exec::forEach(n, CountNeighbours<decltype(leadingOnly)::value>{
                             grid.view(), fields.template get<real>(fieldName::position, 0),
                             fields.template get<real>(fieldName::position, 1),
                             fields.template get<real>(fieldName::position, 2),
                             fields.template get<std::int64_t>(fieldName::id), real(radius), count.data(),
                             idSum.data(), weight.data()});
    };
    if (leadingKind >= 0) search(std::true_type());
    else search(std::false_type());
    ParticleFields sorted;
    fields.download(sorted);
    const std::int64_t* id = sorted.get<std::int64_t>(fieldName::id);
    const auto c = count.download(), s = idSum.download();
    const auto w = weight.download();
    NeighbourResult r{std::vector<std::int64_t>(n), std::vector<std::int64_t>(n), std::vector<double>(n)};
    for (std::size_t k = 0; k < n; ++k)
    {
        r.count[id[k]] = c[k];
        r.idSum[id[k]] = s[k];
        r.weightSum[id[k]] = double(w[k]);
    }
    return r;
}
}
