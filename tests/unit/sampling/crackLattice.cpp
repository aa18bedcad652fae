#include "crackLattice.H"
#include <cmath>

namespace sph::test
{
std::array<int, 3> CrackLattice::cell(std::size_t s) const
{
    const int i = int(s) / (ny * nz), j = (int(s) / nz) % ny, k = int(s) % nz;
    return {i, j, k};
}

CrackLattice crackLattice(int nx, int ny, int nz, bool periodicX)
{
    CrackLattice l;
    l.nx = nx;
    l.ny = ny;
    l.nz = nz;
    l.solid = lattice({0, 0, 0}, nx, ny, nz, crackDp, ParticleKind::solid, 1, 0);
    l.partners = partnersWithin(l.solid, 1.8 * crackDp, periodicX ? nx * crackDp : 0);
    return l;
}

ParticleFields crackState(const CrackLattice& l, const BrokenRule& broken,
                          const std::function<std::array<double, 3>(std::size_t)>& displacement)
{
    std::vector<Particle> ps = lattice({0, 0, 1}, 2, 1, 1, crackDp, ParticleKind::fluid, 0, 1000);
    for (auto p = l.solid.rbegin(); p != l.solid.rend(); ++p) ps.push_back(*p);
    ParticleFields f = makeFields(ps);
    const std::size_t n = ps.size(), solid0 = 2, m = l.solid.size();
    real* X = f.add<real>(fieldName::referencePosition, 3);
    std::int32_t* slot = f.add<std::int32_t>(fieldName::springSlot);
    std::int32_t* mask = f.add<std::int32_t>(fieldName::brokenSpringMask);
    f.add<real>(fieldName::damage);
    real* u = displacement ? f.add<real>(fieldName::displacement, 3) : nullptr;
    for (std::size_t i = 0; i < n; ++i)
    {
        slot[i] = i < solid0 ? -1 : std::int32_t(m - 1 - (i - solid0));
        for (int k = 0; k < 3; ++k) X[k * n + i] = real(ps[i].x[k]);
        mask[i] = 0;
        if (slot[i] < 0) continue;
        const std::size_t s = std::size_t(slot[i]);
        if (u)
        {
            const std::array<double, 3> d = displacement(s);
            for (int k = 0; k < 3; ++k) u[k * n + i] = real(d[k]);
        }
        for (std::size_t k = 0; k < l.partners[s].size(); ++k)
        {
            const std::size_t t = l.partners[s][k];
            const bool marksHere = ((s + t) % 2 == 0) == (s < t);
            if (marksHere && broken(l, std::min(s, t), std::max(s, t))) mask[i] |= std::int32_t(1u << k);
        }
    }
    return f;
}
}
