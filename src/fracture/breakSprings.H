// Per-particle fracture update after each step, launched over the solid
// particles of fracturing materials: particle i evaluates the strain of each
// of its springs (springStrain.H) from reference positions X and displacements
// u (or, with strainTensor, from the two particles' strain tensors), breaks
// those at or above the failure strain (springFailure.H) in its own
// broken-spring mask and writes its damage D_i (final unless fragments
// detach, below). A spring whose partner left
// the domain counts as broken. Both ends of a spring compute the same strain
// bit for bit, so both break in the same step, with no race: each particle
// writes only its own mask.
// Vector fields are component arrays (component k of particle i at [k*n + i]).
//
// Fragments (not in the paper): a particle left with fewer intact springs
// than the corner of an intact lattice block has (minIntactSprings) has no
// meaningful corrected gradient, so the solid's sums give it no forces
// (solver/solidPasses.H). Its remaining springs must then go too, at both
// ends: otherwise a partner still sums the frozen stress of the force-free
// particle through their spring and gets a force with no reaction, an
// energy source at every crack face. DetachFragments, run after
// BreakSprings, breaks every spring of such a particle (both ends decide
// from the same damage values, so both break in the same step), and
// DamageOfMasks then writes the damage of the new masks. A partner may drop
// below the minimum in turn, so the two passes repeat while PendingFragment
// counts a fragment that still has an intact spring; each round breaks all
// springs of those, so the rounds end (most steps need none).
#pragma once
#include "fracture/springFailure.H"
#include "fracture/springNetworkView.H"
#include "fracture/springStrain.H"
#include "sphCore/minimumImage.H"

namespace sph
{
struct BreakSprings
{
    std::size_t n;            // particle count (component stride)
    const real* reference;    // X, 3 components
    const real* displacement; // u = x - X, integrated (never recomputed from x), 3 components
    SpringNetworkView springs;
    std::int32_t* brokenMask; // the same array as springs.brokenMask, updated in place
    real* damageOut;          // D_i
    SpringFailure failure;
    MinimumImage image{};     // springs across a periodic face (sphCore/minimumImage.H)
    // nullptr: the spring's elongation from X and u (springStrain); else the
    // particles' strain tensors (6 components, xx yy zz xy yz xz) and the
    // spring's strain is their mean normal strain (meanNormalStrain)
    const real* strainTensor = nullptr;

    SPH_HD Vec3 at(const real* f, std::size_t i) const { return Vec3(f[i], f[n + i], f[2 * n + i]); }
    SPH_HD SymMat3 tensorAt(std::size_t i) const
    {
        const real* e = strainTensor;
        return SymMat3(e[i], e[n + i], e[2 * n + i], e[3 * n + i], e[4 * n + i], e[5 * n + i]);
    }
    SPH_HD real strainOf(std::size_t i, std::size_t j, const Vec3& Xij, const Vec3& ui) const
    {
        if (strainTensor) return meanNormalStrain(tensorAt(i), tensorAt(j), Xij);
        return springStrain(Xij, ui - at(displacement, j), norm(Xij));
    }

    SPH_HD void operator()(std::size_t i) const
    {
        const Vec3 Xi = at(reference, i), ui = at(displacement, i);
        std::uint32_t mask = std::uint32_t(brokenMask[i]);
        springs.forEachSpring(i, [&](std::size_t j, int k, bool present) {
            const std::uint32_t bit = 1u << k;
            if (mask & bit) return;
            const Vec3 Xij = image(Xi - at(reference, j));
            const bool broken = !present || failure(1, strainOf(i, j, Xij, ui)) == 0;
            if (broken) mask |= bit;
        });
        brokenMask[i] = std::int32_t(mask);
        damageOut[i] = damageOfMask(mask, springs.springCount(i));
    }

    // the same with the failure strain of particle i's material
    SPH_HD void operator()(std::size_t i, real failureStrain) const
    {
        BreakSprings withStrain = *this;
        withStrain.failure = SpringFailure{failureStrain};
        withStrain(i);
    }
};

struct DetachFragments
{
    SpringNetworkView springs;
    std::int32_t* brokenMask;  // the same array as springs.brokenMask, updated in place
    const real* damage;        // D written by BreakSprings (read only here)

    SPH_HD int intact(std::size_t i) const { return intactSpringsOfDamage(damage[i], springs.springCount(i)); }

    // a particle that lost springs and has fewer than minIntactSprings left;
    // one that never had more (a degenerate structure) is left as it is
    SPH_HD bool fragment(std::size_t i) const
    {
        const int left = intact(i);
        return left < springs.springCount(i) && left < minIntactSprings;
    }

    SPH_HD void operator()(std::size_t i) const
    {
        const bool self = fragment(i);
        std::uint32_t mask = std::uint32_t(brokenMask[i]);
        springs.forEachSpring(i, [&](std::size_t j, int k, bool present) {
            if (self || (present && fragment(j))) mask |= 1u << k;
        });
        brokenMask[i] = std::int32_t(mask);
    }
};

// 1 for a fragment that still has intact springs (another round is due)
struct PendingFragment
{
    DetachFragments detach;
    SPH_HD int operator()(std::size_t i) const
    {
        return detach.fragment(i) && detach.intact(i) > 0;
    }
};

struct AddCounts
{
    SPH_HD int operator()(int a, int b) const { return a + b; }
};

struct DamageOfMasks
{
    SpringNetworkView springs;
    real* damageOut;
    SPH_HD void operator()(std::size_t i) const
    {
        damageOut[i] = damageOfMask(std::uint32_t(springs.brokenMask[i]), springs.springCount(i));
    }
};

// Rounds of DetachFragments and DamageOfMasks over n particles while a
// fragment keeps an intact spring (one reduction per round and one to
// stop); over(f) gives the functor Exec launches for the per-particle f
// (e.g. f on the k-th particle of a list). Returns the rounds made.
template <class Exec, class Over>
int detachFragments(std::size_t n, const Over& over, const DetachFragments& detach, const DamageOfMasks& damage)
{
    int rounds = 0;
    while (Exec::transformReduce(n, over(PendingFragment{detach}), 0, AddCounts{}) > 0)
    {
        Exec::forEach(n, over(detach));
        Exec::forEach(n, over(damage));
        ++rounds;
    }
    return rounds;
}
}
