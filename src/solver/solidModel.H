// SolidModel<Exec>: the pseudo-spring solid of the paper's section 3 inside
// SphEngine, present only when the case has solid particles (a fluid-only
// scene allocates and runs none of this). It owns
//   - the pseudo-spring network (built once on the host from the reference
//     positions, CSR by spring slot; fracture/springNetworkView.H),
//   - the solid fields of the particle state: deviatoricStress, strain,
//     referencePosition, springSlot and, when a material has a failure strain,
//     displacement, brokenSpringMask and damage (written and restarted with
//     every other field),
//   - the work arrays of one step, sized for the solid particles.
// Per step (SphEngine::step): afterSort, saveStart, rates (twice), advance
// (after each AdvanceHalfStep) and finishStep (fracture, pressure); with
// sub-cycling saveStart, rates, advance and breakSprings per sub-step
// (SphEngine::subCycleSolid) and updatePressure at the end.
#pragma once
#include "fracture/breakSprings.H"
#include "fracture/pseudoSpringNetwork.H"
#include "particleLists.H"
#include "solidPasses.H"
#include "solverSettings.H"
#include "sphCore/deviceFields.H"
#include "sphCore/fatalError.H"
#include "sphCore/particleKind.H"
#include <algorithm>
#include <array>
#include <type_traits>
#include <vector>

namespace sph
{
namespace solidDetail
{
struct MarkSolid
{
    const std::int8_t* kind;
    CellIndex* flag;
    SPH_HD void operator()(std::size_t i) const { flag[i] = kind[i] == std::int8_t(ParticleKind::solid); }
};

struct FillSlots
{
    std::int32_t* indexOfSlot;
    SPH_HD void operator()(std::size_t s) const { indexOfSlot[s] = -1; }
};

struct ScatterSlots
{
    const std::int32_t* slot;
    std::int32_t* indexOfSlot;
    SPH_HD void operator()(std::size_t i) const
    {
        if (slot[i] >= 0) indexOfSlot[slot[i]] = std::int32_t(i);
    }
};

// Update(i), or Update(i, failure strain of i's material), on the solid
// particles of fracturing materials only (a value initialised R() for the
// others when Update returns one)
template <class Update>
struct OnFracturingSolids
{
    const std::uint32_t* list;
    const std::int32_t* material;
    solidPasses::SolidMaterialTable materials;
    Update update;
    SPH_HD auto operator()(std::size_t k) const
    {
        const std::size_t i = list[k];
        const real failureStrain = materials.failureStrain[material[i]];
        if constexpr (std::is_invocable_v<const Update&, std::size_t, real>)
        {
            if (failureStrain > real(0)) update(i, failureStrain);
        }
        else
        {
            using R = decltype(update(i));
            if (failureStrain > real(0)) return update(i);
            return R();
        }
    }
};
}

template <class Exec>
class SolidModel
{
public:
    // image: the periods of the periodic axes (the neighbour grid's), across
    // which springs join a body that spans the period
    SolidModel(const SolverSettings& settings, DeviceFields<Exec>& fields, const MinimumImage& image = {})
        : settings_(settings), image_(image)
    {
        if (settings.materials.size() > std::size_t(solidPasses::SolidMaterialTable::capacity))
            throw FatalError("Too many materials", "at most " +
                                                       std::to_string(solidPasses::SolidMaterialTable::capacity) +
                                                       " materials are supported with solids");
        for (std::size_t m = 0; m < settings.materials.size(); ++m)
        {
            const Material& mat = settings.materials[m];
            table_.material[m] = mat.isFluid ? ElasticMaterial{} : ElasticMaterial::from(real(mat.E), real(mat.nu), real(mat.rho0));
            table_.failureStrain[m] = mat.isFluid ? real(0) : real(mat.failureStrain);
        }
        fracture_ = settings.anyFracture();
        addFields(fields);
        buildNetwork(fields);
    }

    std::size_t bytes() const
    {
        std::size_t b = offsets_.bytes() + partner_.bytes() + indexOfSlot_.bytes() + flag_.bytes() +
                        list_.bytes() + velocityGradient_.bytes() + deformationGradient_.bytes() +
                        correction_.bytes();
        for (const auto* a : {&startStress_, &startStrain_, &startDisplacement_}) b += a->bytes();
        return b;
    }
    std::size_t springCount() const { return partner_.size(); }
    std::size_t slotCount() const { return offsets_.size() > 0 ? offsets_.size() - 1 : 0; }
    std::size_t solidCount() const { return count_; }
    const CellIndex* list() const { return list_.data(); }  // the solid particles, after afterSort
    bool fracture() const { return fracture_; }

    // After the sort by cell: the solid list and the slot -> index map.
    void afterSort(DeviceFields<Exec>& f)
    {
        const std::size_t n = f.count();
        flag_.resize(n + 1);
        Exec::forEach(n, solidDetail::MarkSolid{f.template get<std::int8_t>(fieldName::kind), flag_.data()});
        count_ = flaggedIndices(flag_, n, list_);
        Exec::forEach(indexOfSlot_.size(), solidDetail::FillSlots{indexOfSlot_.data()});
        Exec::forEach(n, solidDetail::ScatterSlots{f.template get<std::int32_t>(fieldName::springSlot),
                                                   indexOfSlot_.data()});
        for (auto* a : {&startStress_, &startStrain_}) a->resize(6 * count_);
        if (fracture_) startDisplacement_.resize(3 * count_);
        velocityGradient_.resize(9 * count_);
        if (settings_.solid.hourglassAlpha > 0) deformationGradient_.resize(9 * slotCount());
        if (settings_.solid.momentum == SolidMomentumForm::conservative) correction_.resize(9 * slotCount());
    }

    void saveStart(DeviceFields<Exec>& f)
    {
        Exec::forEach(count_, solidPasses::SaveSolidStart{list_.data(), stress(f), strain(f), displacement(f), start()});
    }

    // Algorithm 1 step 5: rates of the solid particles at time t (overwrites
    // what the fluid passes left in ax, ay, az, drho for them)
    void rates(DeviceFields<Exec>& f, real* ax, real* ay, real* az, real* drho, double t)
    {
        const WendlandC2 kernel(real(settings_.h()));
        const real dp = real(settings_.dp);
        const solidPasses::TractionLoad traction = tractionLoad(f, t);
        const Vec3 g = gravity();
        const solidPasses::HourglassView hourglass{
            HourglassControl{real(settings_.solid.hourglassAlpha)},
            f.template get<real>(fieldName::referencePosition),
            fracture_ ? f.template get<real>(fieldName::displacement) : nullptr,
            perSlot(deformationGradient_, f), f.count()};
        if (hourglass.control.alpha > real(0))
            Exec::forEach(count_, solidPasses::SolidDeformationGradient{list_.data(), state(f), springs(f), table_,
                                                                        kernel, hourglass});
        const solidPasses::SlotTensorField correction = perSlot(correction_, f);
        if (correction.perSlot.c)
            Exec::forEach(count_, solidPasses::SolidCorrection{list_.data(), state(f), springs(f), kernel, correction});
        const solidPasses::SolidRates pass{
            list_.data(), state(f), springs(f), table_, kernel,
            ArtificialPressure::from(real(settings_.solid.gamma), kernel.valueAtZero(), kernel.value(dp)),
            real(settings_.solid.beta1), real(settings_.solid.beta2), g, traction, hourglass, dp, ax, ay, az, drho,
            solidPasses::TensorField{velocityGradient_.data(), count_}, correction};
        Exec::forEach(count_, pass);
    }

    // the energy audit's sums over the solid particles at time t (fluidForce:
    // the water's force on them, nullptr without water; atStart: also the
    // elastic energy and the mass)
    solidPasses::SolidEnergySummary energy(DeviceFields<Exec>& f, double t, const real* fluidForce, bool atStart)
    {
        const solidPasses::SolidEnergyTerms terms{list_.data(), state(f), f.template get<real>(fieldName::pressure),
                                                  table_, gravity(), tractionLoad(f, t), fluidForce, f.count(),
                                                  atStart};
        return Exec::transformReduce(count_, terms, solidPasses::SolidEnergySummary{},
                                     solidPasses::CombineSolidEnergy{});
    }

    // the particle index of the fastest solid particle
    std::size_t fastest(DeviceFields<Exec>& f)
    {
        return Exec::transformReduce(count_, solidPasses::SolidSpeed{list_.data(), state(f)},
                                     FastestParticle{}, FasterOf{})
            .index;
    }

    // after AdvanceHalfStep: S, strain and u (predictor or corrector + final)
    void advance(DeviceFields<Exec>& f, const std::array<const real*, 3>& start, const real* ax, const real* ay, const real* az,
                 double dt, bool corrector)
    {
        const solidPasses::AdvanceSolid pass{
            list_.data(), f.template get<std::int32_t>(fieldName::material), f.template get<std::int32_t>(fieldName::tag),
            table_, stress(f), strain(f), displacement(f), this->start(),
            solidPasses::TensorField{velocityGradient_.data(), count_}, start[0], start[1], start[2], ax, ay, az,
            real(dt), corrector};
        Exec::forEach(count_, pass);
    }

    // end of the step: springs break on the new state (eqs. 21-22 see them
    // from the next step on) and the pressure field follows the density
    void finishStep(DeviceFields<Exec>& f)
    {
        breakSprings(f);
        updatePressure(f);
    }

    // with fracture: springs whose strain reached the failure strain break,
    // then those of particles left as fragments (fracture/breakSprings.H)
    void breakSprings(DeviceFields<Exec>& f)
    {
        if (!fracture_) return;
        const SpringNetworkView network = springs(f);
        std::int32_t* mask = f.template get<std::int32_t>(fieldName::brokenSpringMask);
        real* damage = f.template get<real>(fieldName::damage);
        const std::int32_t* material = f.template get<std::int32_t>(fieldName::material);
        const auto overList = [&](auto particleUpdate) {
            return solidDetail::OnFracturingSolids<decltype(particleUpdate)>{list_.data(), material, table_,
                                                                             particleUpdate};
        };
        const real* strainTensor = settings_.solid.springStrain == SpringStrainMeasure::particleStrain
                                       ? f.template get<real>(fieldName::strain)
                                       : nullptr;
        Exec::forEach(count_, overList(BreakSprings{f.count(), f.template get<real>(fieldName::referencePosition),
                                                    f.template get<real>(fieldName::displacement), network, mask,
                                                    damage, SpringFailure{0}, image_, strainTensor}));
        detachFragments<Exec>(count_, overList, DetachFragments{network, mask, damage},
                              DamageOfMasks{network, damage});
    }

    void updatePressure(DeviceFields<Exec>& f)
    {
        Exec::forEach(count_, solidPasses::SolidEos{list_.data(), f.template get<real>(fieldName::density),
                                                    f.template get<std::int32_t>(fieldName::material), table_,
                                                    f.template get<real>(fieldName::pressure)});
    }

private:
    // The solid fields, zero-filled where the state does not have them yet
    // (the first start): the reference position is the initial position.
    void addFields(DeviceFields<Exec>& f)
    {
        const std::size_t n = f.count();
        f.template add<real>(fieldName::deviatoricStress, 6);
        f.template add<real>(fieldName::strain, 6);
        if (!f.has(fieldName::referencePosition))
        {
            real* X = f.template add<real>(fieldName::referencePosition, 3);
            Exec::copy(X, f.template get<real>(fieldName::position), 3 * n);
        }
        if (fracture_)
        {
            f.template add<real>(fieldName::displacement, 3);
            f.template add<std::int32_t>(fieldName::brokenSpringMask);
            f.template add<real>(fieldName::damage);
        }
        if (!f.has(fieldName::springSlot))
        {
            // slots in the order of the particles of the initial state
            std::vector<std::int8_t> kind(n);
            Exec::toHost(kind.data(), f.template get<std::int8_t>(fieldName::kind), n);
            std::vector<std::int32_t> slot(n, -1);
            std::int32_t next = 0;
            for (std::size_t i = 0; i < n; ++i)
                if (kind[i] == std::int8_t(ParticleKind::solid)) slot[i] = next++;
            Exec::toDevice(f.template add<std::int32_t>(fieldName::springSlot), slot.data(), n);
        }
    }

    // The network over the slots, from the reference positions; springs join
    // particles of the same body only. Deterministic, so a restart rebuilds
    // the very network of the first start (the slot and mask fields carry the rest).
    void buildNetwork(DeviceFields<Exec>& f)
    {
        const std::size_t n = f.count();
        std::vector<std::int32_t> slot(n), body(n);
        std::vector<real> X(3 * n);
        Exec::toHost(slot.data(), f.template get<std::int32_t>(fieldName::springSlot), n);
        Exec::toHost(body.data(), f.template get<std::int32_t>(fieldName::body), n);
        Exec::toHost(X.data(), f.template get<real>(fieldName::referencePosition), 3 * n);
        std::size_t slots = 0;
        for (std::int32_t s : slot) slots = std::max<std::size_t>(slots, std::size_t(s + 1));
        std::vector<real> xs(slots), ys(slots), zs(slots);
        std::vector<std::int32_t> group(slots, -1);
        for (std::size_t i = 0; i < n; ++i)
        {
            if (slot[i] < 0) continue;
            const std::size_t s = std::size_t(slot[i]);
            xs[s] = X[i];
            ys[s] = X[n + i];
            zs[s] = X[2 * n + i];
            group[s] = body[i];
        }
        const PseudoSpringNetwork net = buildPseudoSpringNetwork(slots, xs.data(), ys.data(), zs.data(), group.data(),
                                                                 settings_.solid.springRadius * settings_.dp, image_);
        offsets_.upload(net.offsets);
        partner_.upload(net.partner);
        indexOfSlot_.resize(slots);
    }

    Vec3 gravity() const { return Vec3(real(settings_.gravity.x), real(settings_.gravity.y), real(settings_.gravity.z)); }
    // the traction zones' load at time t (with its ramp): c t dp^2 per particle,
    // c of the momentum form (solidPasses::TractionLoad)
    solidPasses::TractionLoad tractionLoad(DeviceFields<Exec>& f, double t)
    {
        const double dp = double(real(settings_.dp));
        const double ramp = settings_.tractionRampTime > 0 ? std::min(1.0, t / settings_.tractionRampTime) : 1.0;
        const double c = solidPasses::TractionLoad::faceFactor(settings_.solid.momentum);
        return {f.has(fieldName::tractionStress) ? f.template get<real>(fieldName::tractionStress) : nullptr, f.count(),
                real(c * dp * dp * ramp)};
    }

    // a per-slot tensor array (empty: a view with perSlot.c = nullptr)
    solidPasses::SlotTensorField perSlot(DeviceArray<real, Exec>& a, DeviceFields<Exec>& f)
    {
        return {solidPasses::TensorField{a.size() ? a.data() : nullptr, slotCount()},
                f.template get<std::int32_t>(fieldName::springSlot)};
    }
    SpringNetworkView springs(DeviceFields<Exec>& f)
    {
        return {offsets_.data(), partner_.data(), f.template get<std::int32_t>(fieldName::springSlot),
                indexOfSlot_.data(),
                fracture_ ? f.template get<std::int32_t>(fieldName::brokenSpringMask) : nullptr};
    }
    solidPasses::SolidStateView state(DeviceFields<Exec>& f)
    {
        const char* pos = fieldName::position;
        const char* vel = fieldName::velocity;
        return {f.template get<real>(pos, 0), f.template get<real>(pos, 1), f.template get<real>(pos, 2),
                f.template get<real>(vel, 0), f.template get<real>(vel, 1), f.template get<real>(vel, 2),
                f.template get<real>(fieldName::mass), f.template get<real>(fieldName::density),
                f.template get<std::int32_t>(fieldName::material), stress(f), image_};
    }
    solidPasses::SymTensorField stress(DeviceFields<Exec>& f)
    {
        return {f.template get<real>(fieldName::deviatoricStress), f.count()};
    }
    solidPasses::SymTensorField strain(DeviceFields<Exec>& f)
    {
        return {f.template get<real>(fieldName::strain), f.count()};
    }
    solidPasses::VectorField displacement(DeviceFields<Exec>& f)
    {
        return {fracture_ ? f.template get<real>(fieldName::displacement) : nullptr, f.count()};
    }
    solidPasses::SolidStart start()
    {
        return {{startStress_.data(), count_}, {startStrain_.data(), count_}, {startDisplacement_.data(), count_}};
    }

    SolverSettings settings_;
    MinimumImage image_;
    solidPasses::SolidMaterialTable table_{};
    bool fracture_ = false;
    DeviceArray<std::int32_t, Exec> offsets_, partner_, indexOfSlot_;
    DeviceArray<CellIndex, Exec> flag_, list_;
    std::size_t count_ = 0;
    DeviceArray<real, Exec> startStress_, startStrain_, startDisplacement_, velocityGradient_;
    DeviceArray<real, Exec> deformationGradient_;  // per slot, with hourglass control only
    DeviceArray<real, Exec> correction_;           // B per slot, with the conservative momentum form only
};
}
