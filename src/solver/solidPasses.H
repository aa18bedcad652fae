// Per-particle functors of the pseudo-spring solid (paper section 3), launched
// over the list of solid particles (entry k is particle list[k]). The work
// arrays of the step (start values, velocity gradient) are indexed by k, so
// they are sized for the solid particles only.
//
// One evaluation of the rates (Algorithm 1, step 5) is one pass, SolidRates:
// a first loop over the intact springs of i builds A_i and B_i = A_i^-1
// (eq. 20); a second loop sums, with fWhat_ij = f_ij B_i gradW_ij,
//   l_i            velocity gradient, eq. (19)          -> strain rate, spin (eqs. 17-18)
//   drho_i/dt      continuity, eq. (21)
//   dv_i/dt        momentum with pi_ij and P^a_ij, eqs. (15), (22)
// With the paper's form every term of i uses B_i only, so B is not stored; the
// conservative form stores B of every solid particle first (SolidCorrection)
// and SolidRates reads it instead of computing it again. A particle whose A_i
// is degenerate (its intact springs do not span 3D) gets no solid rates. The solid pressure
// p = K (rho/rho0 - 1) (section 3.2) is evaluated from the density on the fly.
// With hourglass control (solid/hourglassControl.H, not in the paper) a pass
// SolidDeformationGradient first stores F_i of every solid particle, and
// SolidRates adds the restoring spring forces.
// AdvanceSolid then advances S (Jaumann rate, eq. 16), the strain and, with
// fracture, the displacement u with the predictor-corrector of Algorithm 1.
#pragma once
#include "energyAudit.H"
#include "fracture/springFailure.H"
#include "fracture/springNetworkView.H"
#include "integration/predictorCorrector.H"
#include "solid/artificialPressure.H"
#include "solid/deviatoricStressRate.H"
#include "solid/elasticMaterial.H"
#include "solid/hourglassControl.H"
#include "solid/kernelGradientCorrection.H"
#include "solid/solidArtificialViscosity.H"
#include "solid/solidEnergy.H"
#include "solid/solidMomentum.H"
#include "solid/solidPredictorCorrector.H"
#include "solid/velocityGradient.H"
#include "sphCore/minimumImage.H"
#include "sphCore/particleFields.H"
#include "sphCore/wendlandKernel.H"

namespace sph::solidPasses
{
// The elastic materials by material index (the particles' "material" field),
// passed by value to the kernels.
struct SolidMaterialTable
{
    static constexpr int capacity = 16;
    ElasticMaterial material[capacity];
    real failureStrain[capacity];  // 0: the material does not fracture
    SPH_HD const ElasticMaterial& of(std::int32_t m) const { return material[m]; }
};

// symmetric tensor field of 6 components (xx yy zz xy yz xz), component-major
struct SymTensorField
{
    real* c;
    std::size_t n;
    SPH_HD SymMat3 load(std::size_t i) const
    {
        return SymMat3(c[i], c[n + i], c[2 * n + i], c[3 * n + i], c[4 * n + i], c[5 * n + i]);
    }
    SPH_HD void store(std::size_t i, const SymMat3& s) const
    {
        c[i] = s.xx; c[n + i] = s.yy; c[2 * n + i] = s.zz; c[3 * n + i] = s.xy; c[4 * n + i] = s.yz; c[5 * n + i] = s.xz;
    }
};

// 3-component vector field, component-major
struct VectorField
{
    real* c;
    std::size_t n;
    SPH_HD Vec3 load(std::size_t i) const { return Vec3(c[i], c[n + i], c[2 * n + i]); }
    SPH_HD void store(std::size_t i, const Vec3& v) const { c[i] = v.x; c[n + i] = v.y; c[2 * n + i] = v.z; }
};

// full tensor of 9 components (row-major entries), component-major
struct TensorField
{
    real* c;
    std::size_t n;
    SPH_HD Mat3 load(std::size_t k) const
    {
        return Mat3(c[k], c[n + k], c[2 * n + k], c[3 * n + k], c[4 * n + k], c[5 * n + k], c[6 * n + k],
                    c[7 * n + k], c[8 * n + k]);
    }
    SPH_HD void store(std::size_t k, const Mat3& m) const
    {
        for (int r = 0; r < 3; ++r)
            for (int col = 0; col < 3; ++col) c[(3 * r + col) * n + k] = m.a[r][col];
    }
};

// A full tensor per spring slot (a solid particle's place in the network,
// its "springSlot" field), read and written through the particle's index:
// it takes 36 bytes per solid particle, not per particle of the scene. A
// particle without springs (slot -1) has none: it loads zero and stores
// nothing.
struct SlotTensorField
{
    TensorField perSlot;         // n = the network's slots
    const std::int32_t* slot;    // per particle
    SPH_HD Mat3 load(std::size_t i) const { return slot[i] < 0 ? Mat3() : perSlot.load(std::size_t(slot[i])); }
    SPH_HD void store(std::size_t i, const Mat3& m) const
    {
        if (slot[i] >= 0) perSlot.store(std::size_t(slot[i]), m);
    }
};

// The solid state every pass reads (particle-indexed). Pair separations go
// through image (the nearest periodic image: springs may cross a periodic face).
struct SolidStateView
{
    const real *x, *y, *z, *vx, *vy, *vz, *mass, *rho;
    const std::int32_t* material;
    SymTensorField S;  // deviatoric stress
    MinimumImage image{};
    SPH_HD Vec3 position(std::size_t i) const { return Vec3(x[i], y[i], z[i]); }
    SPH_HD Vec3 velocity(std::size_t i) const { return Vec3(vx[i], vy[i], vz[i]); }
    // x_i - x_j for the position xi of particle i
    SPH_HD Vec3 separation(const Vec3& xi, std::size_t j) const { return image(xi - position(j)); }
};

// Prescribed surface load of the traction zones (t_i: the "tractionStress"
// field, set on the particles of the loaded face's surface layer): the force
// c t_i dp^2 ramp(t) on each, c = faceFactor of the solid's momentum form.
// The paper's eq. (22) (B_i on both stress terms): on a flat face the
// corrected gradient makes sum_j V_j What_ij = -n/dp exactly (linear
// consistency with only the layer below contributing normal components), so
// it gives a surface particle of uniform stress sigma the force
// 2 sigma.n dp^2, and a load of 2 t dp^2 holds sigma.n = t at the face; that
// form does not conserve momentum there, so the body carries less than the
// 2 t A applied (the mid-bar stress of the engine test: 1.27 t). The
// conservative form's internal forces sum to zero, so the body carries all
// of the applied load: t dp^2 per particle, t A in all (a factor 2 there
// doubled the load: mid-bar 2.09 t before 2026-12-22).
struct TractionLoad
{
    const real* stress;  // 3 n, or nullptr without traction zones
    std::size_t n;
    real areaTimesRamp;  // c dp^2 * min(1, t / rampTime)
    static double faceFactor(SolidMomentumForm form) { return form == SolidMomentumForm::conservative ? 1.0 : 2.0; }
    SPH_HD Vec3 force(std::size_t i) const
    {
        if (!stress) return Vec3();
        return Vec3(stress[i], stress[n + i], stress[2 * n + i]) * areaTimesRamp;
    }
};

// The hourglass part of SolidRates: F_i of each solid particle (per slot)
// and the reference positions X.
struct HourglassView
{
    HourglassControl control;  // alpha = 0: off
    const real* X;             // reference positions, 3 n
    const real* u;             // displacements, 3 n (with fracture), or nullptr
    SlotTensorField F;         // deformation gradients, per slot
    std::size_t n;
    SPH_HD Vec3 reference(std::size_t i) const { return Vec3(X[i], X[n + i], X[2 * n + i]); }
    // X_j - X_i (its nearest periodic image)
    SPH_HD Vec3 referenceSeparation(const SolidStateView& s, std::size_t i, std::size_t j) const
    {
        return s.image(reference(j) - reference(i));
    }
    // x_j - x_i; from X_ji + u_ji where the displacement is kept, which keeps
    // the precision of small separations of a body far from the origin in FP32
    SPH_HD Vec3 separation(const SolidStateView& s, std::size_t i, std::size_t j) const
    {
        if (!u) return s.image(s.position(j) - s.position(i));
        return referenceSeparation(s, i, j) +
               (Vec3(u[j], u[n + j], u[2 * n + j]) - Vec3(u[i], u[n + i], u[2 * n + i]));
    }
};

// F_i = G_i A0_i^-1 over the intact springs (solid/hourglassControl.H)
struct SolidDeformationGradient
{
    const std::uint32_t* list;
    SolidStateView s;
    SpringNetworkView springs;
    SolidMaterialTable materials;
    WendlandC2 kernel;
    HourglassView hourglass;

    SPH_HD void operator()(std::size_t k) const
    {
        const std::size_t i = list[k];
        DeformationGradientSums sums;
        int intact = 0;
        springs.forEachIntactSpring(i, [&](std::size_t j, int) {
            const Vec3 Xij = hourglass.referenceSeparation(s, j, i);
            const real w = s.mass[j] / materials.of(s.material[j]).rho0;
            sums.add(w, -Xij, hourglass.separation(s, i, j), kernel.gradient(Xij));
            ++intact;
        });
        // interior particles only (the full, symmetric stencil): there F is exact
        // for quadratic fields such as bending; a one-sided estimate at a surface
        // or crack face is not, and penalising its error softened a bending plate
        const bool interior = intact >= HourglassControl::fullStencil;
        hourglass.F.store(i, interior ? sums.deformationGradient(KernelGradientCorrection()) : Mat3());
    }
};

// B_i = A_i^-1 of eq. (20) over the intact springs of i (f_ij = 0 drops a
// spring from every sum); false, and B = 0, for a particle with fewer intact
// springs than a cube corner has (minIntactSprings) or whose springs no longer
// span 3D (a fragment of a few particles, a ligament at a crack face): it has
// no meaningful corrected gradient. With 1-3 springs left the crack-branching
// plate (dp = 0.5 mm) got densities of 0.3-2.6 rho0 and runaway speeds, so
// such a particle feels no solid forces (it moves on as a free fragment) and
// keeps its density; with fracture its springs are broken at both ends
// (fracture/breakSprings.H, DetachFragments).
template <class Springs>
SPH_HD SPH_INLINE bool springCorrection(const SolidStateView& s, const Springs& springs, const WendlandC2& kernel,
                                        std::size_t i, Mat3& B)
{
    const Vec3 xi = s.position(i);
    Mat3 A;
    int intact = 0;
    springs.forEachIntactSpring(i, [&](std::size_t j, int) {
        const Vec3 xij = s.separation(xi, j);
        A += correctionMatrixTerm(real(1), s.mass[j], s.rho[j], xij, kernel.gradient(xij));
        ++intact;
    });
    const KernelGradientCorrection correction;
    if (intact < minIntactSprings || !correction.invertible(A))
    {
        B = Mat3();
        return false;
    }
    B = correction.invert(A);
    return true;
}

// With the conservative momentum form: B_i of every solid particle (per
// slot), for its partners' sums.
struct SolidCorrection
{
    const std::uint32_t* list;
    SolidStateView s;
    SpringNetworkView springs;
    WendlandC2 kernel;
    SlotTensorField B;
    SPH_HD void operator()(std::size_t k) const
    {
        const std::size_t i = list[k];
        Mat3 Bi;
        springCorrection(s, springs, kernel, i, Bi);
        B.store(i, Bi);
    }
};

struct SolidRates
{
    const std::uint32_t* list;
    SolidStateView s;
    SpringNetworkView springs;
    SolidMaterialTable materials;
    WendlandC2 kernel;
    ArtificialPressure artificialPressure;  // gamma = 0: off
    real beta1, beta2;                      // artificial viscosity (both 0: off)
    Vec3 gravity;
    TractionLoad traction;
    HourglassView hourglass;                // control.alpha = 0: off (F unused)
    real dp;
    real *ax, *ay, *az, *drho;              // particle-indexed rates
    TensorField velocityGradient;           // l_i, list-indexed
    SlotTensorField correction;             // B_j per slot (SolidCorrection); perSlot.c = nullptr:
                                            // the paper's form of eq. (22)

    SPH_HD void operator()(std::size_t k) const
    {
        const std::size_t i = list[k];
        const ElasticMaterial& mat = materials.of(s.material[i]);
        const Vec3 xi = s.position(i), vi = s.velocity(i);
        const real rhoi = s.rho[i];

        // B_i: stored by SolidCorrection with the conservative form (zero where
        // the correction is not valid), else computed here
        Mat3 B;
        const bool valid = correction.perSlot.c ? determinant(B = correction.load(i)) != real(0)
                                        : springCorrection(s, springs, kernel, i, B);
        if (!valid)
        {
            const Vec3 a = gravity + traction.force(i) * (real(1) / s.mass[i]);
            ax[i] = a.x;
            ay[i] = a.y;
            az[i] = a.z;
            drho[i] = 0;
            velocityGradient.store(k, Mat3());
            return;
        }
        const real pi = mat.pressure(rhoi);
        const SymMat3 sigmai = cauchyStress(s.S.load(i), pi);
        const ArtificialViscosity av = solidArtificialViscosity(mat, kernel.h, beta1, beta2);
        const bool viscous = beta1 > real(0) || beta2 > real(0);
        Mat3 l;
        real densityRate = 0;
        Vec3 acc;
        springs.forEachIntactSpring(i, [&](std::size_t j, int) {
            const Vec3 xij = s.separation(xi, j);
            const real r = norm(xij);
            const Vec3 fWhat = correctedGradient(B, xij * kernel.gradientFactor(r));
            const Vec3 vj = s.velocity(j);
            const real rhoj = s.rho[j], mj = s.mass[j];
            l += velocityGradientTerm(mj, rhoj, vi, vj, fWhat);         // eq. (19)
            densityRate += solidContinuityTerm(mj, vi - vj, fWhat);    // eq. (21)
            const real pj = mat.pressure(rhoj);
            const real piij = viscous ? av(xij, vi - vj, rhoi, rhoj) : real(0);              // eq. (7)
            const real Pa = artificialPressure.gamma > real(0)
                                ? artificialPressure(pi, rhoi, pj, rhoj, kernel.value(r)) : real(0);  // eq. (15)
            const SymMat3 sigmaj = cauchyStress(s.S.load(j), pj);
            if (correction.perSlot.c)
                acc += solidMomentumTermConservative(mj, sigmai, rhoi, sigmaj, rhoj, piij, Pa, fWhat,
                                                     correctedGradient(correction.load(j), xij * kernel.gradientFactor(r)));
            else
                acc += solidMomentumTerm(mj, sigmai, rhoi, sigmaj, rhoj, piij, Pa, fWhat);  // eq. (22)
        });
        if (hourglass.control.alpha > real(0))
        {
            const Mat3 Fi = hourglass.F.load(i);
            if (validDeformationGradient(Fi))
                springs.forEachIntactSpring(i, [&](std::size_t j, int) {
                    const Mat3 Fj = hourglass.F.load(j);
                    if (!validDeformationGradient(Fj)) return;
                    acc += hourglass.control.force(Fi, Fj, hourglass.referenceSeparation(s, i, j),
                                                  hourglass.separation(s, i, j),
                                                  mat.E, dp) * (real(1) / s.mass[i]);
                });
        }
        const Vec3 a = acc + gravity + traction.force(i) * (real(1) / s.mass[i]);
        ax[i] = a.x;
        ay[i] = a.y;
        az[i] = a.z;
        drho[i] = densityRate;
        velocityGradient.store(k, l);
    }
};

// The solid state at the start of the step (list-indexed), for the corrector.
struct SolidStart
{
    SymTensorField S, strain;
    VectorField displacement;  // c = nullptr without fracture
};

struct SaveSolidStart
{
    const std::uint32_t* list;
    SymTensorField S, strain;
    VectorField displacement;
    SolidStart start;
    SPH_HD void operator()(std::size_t k) const
    {
        const std::size_t i = list[k];
        start.S.store(k, S.load(i));
        start.strain.store(k, strain.load(i));
        if (displacement.c) start.displacement.store(k, displacement.load(i));
    }
};

// Algorithm 1 for the solid's own state: predictor (corrector = false) or
// corrector and final extrapolation (corrector = true) of S and strain with
// the rates of eqs. (16)-(18), and of the displacement u with the velocity the
// position uses (AdvanceHalfStep in sphEngine.H): v^n in the predictor,
// v^{n+1/2} = v^n + dt/2 a^{n+1/2} in the corrector. Clamped particles keep u = 0.
struct AdvanceSolid
{
    const std::uint32_t* list;
    const std::int32_t* material;
    const std::int32_t* tag;
    SolidMaterialTable materials;
    SymTensorField S, strain;
    VectorField displacement;
    SolidStart start;
    TensorField velocityGradient;
    const real *vx0, *vy0, *vz0;  // velocity at the start of the step (particle-indexed)
    const real *ax, *ay, *az;     // acceleration of this evaluation
    real dt;
    bool corrector;

    SPH_HD void operator()(std::size_t k) const
    {
        const std::size_t i = list[k];
        const Mat3 l = velocityGradient.load(k);
        const SymMat3 strainRateNow = strainRate(l);
        const SymMat3 stressRate = DeviatoricStressRate{materials.of(material[i]).mu}(strainRateNow, S.load(i), spin(l));
        const SolidConstitutiveState yn{start.strain.load(k), start.S.load(k)};
        const SolidPredictorCorrector scheme{dt};
        const SolidConstitutiveState half = scheme.halfStep(yn, strainRateNow, stressRate);
        const SolidConstitutiveState next = corrector ? SolidPredictorCorrector::finish(half, yn) : half;
        S.store(i, next.deviatoricStress);
        strain.store(i, next.strain);
        if (!displacement.c || (tag[i] & tagClamped)) return;
        const HalfStep halfStep{dt};
        const Vec3 v0(vx0[i], vy0[i], vz0[i]);
        const Vec3 u0 = start.displacement.load(k);
        const Vec3 rate = corrector ? halfStep(v0, Vec3(ax[i], ay[i], az[i])) : v0;
        const Vec3 uHalf = halfStep(u0, rate);
        displacement.store(i, corrector ? FinalExtrapolation()(uHalf, u0) : uHalf);
    }
};

// p = K (rho/rho0 - 1) of the final density, so a written state is consistent
struct SolidEos
{
    const std::uint32_t* list;
    const real* rho;
    const std::int32_t* material;
    SolidMaterialTable materials;
    real* p;
    SPH_HD void operator()(std::size_t k) const
    {
        const std::size_t i = list[k];
        p[i] = materials.of(material[i]).pressure(rho[i]);
    }
};

// The solid's energy audit (a run-time check, not in the paper;
// SphEngine::auditSolidEnergy): sums over the solid particles of the kinetic
// energy and of the power v.(m g + f_traction + f_water) of the loads after
// every step; at the start also of the elastic energy (solid/solidEnergy.H)
// and of the mass.
struct SolidEnergySummary
{
    double kinetic = 0, power = 0, elastic = 0, mass = 0;
    double water = 0;  // the part of power from the water, v.f_water (the fluid audit's P_w)
};

struct CombineSolidEnergy
{
    SPH_HD SolidEnergySummary operator()(const SolidEnergySummary& a, const SolidEnergySummary& b) const
    {
        return {a.kinetic + b.kinetic, a.power + b.power, a.elastic + b.elastic, a.mass + b.mass, a.water + b.water};
    }
};

struct SolidEnergyTerms
{
    const std::uint32_t* list;
    SolidStateView s;
    const real* p;
    SolidMaterialTable materials;
    Vec3 gravity;
    TractionLoad traction;
    const real* fluidForce;  // 3 n (eq. 24), nullptr without water
    std::size_t n;
    bool atStart;            // also the elastic energy and the mass
    SPH_HD SolidEnergySummary operator()(std::size_t k) const
    {
        const std::size_t i = list[k];
        const Vec3 v = s.velocity(i);
        const Vec3 water = fluidForce ? Vec3(fluidForce[i], fluidForce[n + i], fluidForce[2 * n + i]) : Vec3();
        SolidEnergySummary e;
        e.kinetic = kineticEnergy(s.mass[i], v);
        e.water = dot(v, water);
        e.power = dot(v, gravity * s.mass[i] + traction.force(i)) + e.water;
        if (atStart)
        {
            const ElasticMaterial& mat = materials.of(s.material[i]);
            e.elastic = elasticEnergy(s.mass[i], s.rho[i], s.S.load(i), p[i], mat.mu, mat.K);
            e.mass = s.mass[i];
        }
        return e;
    }
};

// the speed of solid particle list[k] (SolidModel::fastest)
struct SolidSpeed
{
    const std::uint32_t* list;
    SolidStateView s;
    SPH_HD FastestParticle operator()(std::size_t k) const
    {
        const std::size_t i = list[k];
        const Vec3 v = s.velocity(i);
        return {dot(v, v), std::uint32_t(i)};
    }
};
}
