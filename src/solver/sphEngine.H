// SphEngine<Exec>: the particle engine written once for both backends.
// Every loop is a functor launched through Exec::forEach, so the CPU and the
// GPU run the same arithmetic.
#pragma once
#include "couplingPasses.H"
#include "energyAudit.H"
#include "fluidRates.H"
#include "integration/predictorCorrector.H"
#include "particleEngine.H"
#include "particleLists.H"
#include "solidModel.H"
#include "sphCore/deviceFields.H"
#include "sphCore/neighbourGrid.H"
#include "sphCore/particleKind.H"
#include "wallContactPass.H"
#include <array>
#include <chrono>
#include <optional>
#include <limits>

namespace sph
{
namespace engineDetail
{
// Positions, velocities and densities of all particles (SoA pointers).
struct MotionView
{
    real *x, *y, *z, *vx, *vy, *vz, *rho;
    const std::int8_t* kind;
    const std::int32_t* tag;
    SPH_HD bool moves(std::size_t i) const
    {
        return kind[i] != std::int8_t(ParticleKind::wall) && !(tag[i] & tagClamped);
    }
};

// Rates of change of one evaluation: acceleration and density rate.
struct RateView
{
    real *ax, *ay, *az, *drho;
};

// The state at the start of the step, kept for the corrector.
struct StartView
{
    real *x, *y, *z, *vx, *vy, *vz, *rho;
};

struct SaveStart
{
    MotionView m;
    StartView s;
    SPH_HD void operator()(std::size_t i) const
    {
        s.x[i] = m.x[i]; s.y[i] = m.y[i]; s.z[i] = m.z[i];
        s.vx[i] = m.vx[i]; s.vy[i] = m.vy[i]; s.vz[i] = m.vz[i];
        s.rho[i] = m.rho[i];
    }
};

// Free fall: gravity on fluid particles, nothing on walls and solids.
struct GravityRates
{
    const std::int8_t* kind;
    RateView r;
    real gx, gy, gz;
    SPH_HD void operator()(std::size_t i) const
    {
        const bool fluid = kind[i] == std::int8_t(ParticleKind::fluid);
        r.ax[i] = fluid ? gx : real(0);
        r.ay[i] = fluid ? gy : real(0);
        r.az[i] = fluid ? gz : real(0);
        r.drho[i] = 0;
    }
};

// Algorithm 1 predictor (corrector = false) or corrector followed by the
// final extrapolation (corrector = true), per particle
// (integration/predictorCorrector.H).
struct AdvanceHalfStep
{
    MotionView m;
    StartView s;
    RateView r;
    FluidPredictorCorrector scheme;
    bool corrector;
    SPH_HD void operator()(std::size_t i) const
    {
        if (!m.moves(i)) return;
        const FluidState sn{Vec3(s.x[i], s.y[i], s.z[i]), Vec3(s.vx[i], s.vy[i], s.vz[i]), s.rho[i]};
        const Vec3 a(r.ax[i], r.ay[i], r.az[i]);
        const FluidState next = corrector ? scheme.finish(scheme.correct(sn, a, r.drho[i]), sn)
                                          : scheme.predict(sn, a, r.drho[i]);
        m.x[i] = next.position.x; m.y[i] = next.position.y; m.z[i] = next.position.z;
        m.vx[i] = next.velocity.x; m.vy[i] = next.velocity.y; m.vz[i] = next.velocity.z;
        m.rho[i] = next.density;
    }
};

// false for NaN and +-inf (IEEE: v - v is 0 exactly for every finite v)
SPH_HD SPH_INLINE bool finite(real v) { return v - v == real(0); }

// The domain box of the case (closed), where particles may be. A periodic
// axis has no faces to leave through: the water is wrapped into the period
// (WrapIntoPeriod); walls and solids are not (a solid's springs join the
// nearest periodic images, sphCore/minimumImage.H, whatever the positions),
// and the neighbour grid clamps one that drifted across a face into the edge
// cell, where it still finds its neighbours while it is less than a cell out.
struct DomainBox
{
    real lo[3], hi[3];
    unsigned periodic;  // bit k: axis k is periodic
    SPH_HD bool contains(real x, real y, real z) const
    {
        const real p[3] = {x, y, z};
        for (int k = 0; k < 3; ++k)
            if (!(periodic & (1u << k)) && !(p[k] >= lo[k] && p[k] <= hi[k])) return false;
        return true;
    }
};

// Start of a step on a periodic scene: a water particle that has crossed a
// periodic face comes back through the opposite one (the neighbour grid sees
// its images across the face).
struct WrapIntoPeriod
{
    real *x, *y, *z;
    const std::int8_t* kind;
    real origin[3], period[3];  // period 0: not periodic
    SPH_HD void operator()(std::size_t i) const
    {
        if (kind[i] != std::int8_t(ParticleKind::fluid)) return;
        real* p[3] = {x, y, z};
        for (int k = 0; k < 3; ++k)
        {
            if (!(period[k] > 0)) continue;
            real v = p[k][i] - period[k] * floor((p[k][i] - origin[k]) / period[k]);
            if (v >= origin[k] + period[k]) v -= period[k];  // round-off at the upper face
            p[k][i] = v;
        }
    }
};

// What the health reduction gives for a set of particles: the smallest fault
// key (id << 3 | FaultField; noFault when healthy), the largest |v|^2, the
// largest fluid density, and the count of particles outside the domain by kind.
struct HealthSummary
{
    static constexpr std::uint64_t noFault = ~std::uint64_t(0);
    std::uint64_t fault = noFault;
    real speed2 = 0;
    real fluidDensity = 0;
    std::uint32_t outside[numParticleKinds] = {};
};

struct CombineHealth
{
    SPH_HD HealthSummary operator()(const HealthSummary& a, const HealthSummary& b) const
    {
        HealthSummary r;
        r.fault = a.fault < b.fault ? a.fault : b.fault;
        r.speed2 = a.speed2 > b.speed2 ? a.speed2 : b.speed2;
        r.fluidDensity = a.fluidDensity > b.fluidDensity ? a.fluidDensity : b.fluidDensity;
        for (int k = 0; k < numParticleKinds; ++k) r.outside[k] = a.outside[k] + b.outside[k];
        return r;
    }
};

// One particle's part of the health check after a step (the rule is
// ParticleEngine::step's): the first failed test in FaultField order.
struct CheckHealth
{
    const real *x, *y, *z, *vx, *vy, *vz, *rho, *p;
    const std::int8_t* kind;
    const std::int64_t* id;  // nullptr: the index names the particle
    DomainBox box;
    real speed2Limit, rhoLow, rhoHigh;
    SPH_HD HealthSummary operator()(std::size_t i) const
    {
        HealthSummary s;
        const real v2 = vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i];
        s.speed2 = v2;
        const int k = kind[i];
        if (k >= 0 && k < numParticleKinds && !box.contains(x[i], y[i], z[i])) s.outside[k] = 1;
        if (k == int(ParticleKind::fluid) && finite(rho[i])) s.fluidDensity = rho[i];
        FaultField f;
        if (!finite(x[i]) || !finite(y[i]) || !finite(z[i])) f = FaultField::position;
        else if (!finite(vx[i]) || !finite(vy[i]) || !finite(vz[i])) f = FaultField::velocity;
        else if (!(v2 <= speed2Limit)) f = FaultField::speed;
        else if (!finite(rho[i])) f = FaultField::density;
        else if (k == int(ParticleKind::fluid) && !(rho[i] > rhoLow && rho[i] < rhoHigh)) f = FaultField::densityRange;
        else if (!finite(p[i])) f = FaultField::pressure;
        else return s;
        const std::uint64_t who = id ? std::uint64_t(id[i]) : std::uint64_t(i);
        s.fault = (who << 3) | std::uint64_t(f);
        return s;
    }
};

// keep[i] = 1 for a particle inside the domain box
struct MarkInside
{
    const real *x, *y, *z;
    DomainBox box;
    std::uint32_t* keep;
    SPH_HD void operator()(std::size_t i) const { keep[i] = box.contains(x[i], y[i], z[i]) ? 1u : 0u; }
};

// the smallest index of a particle with the given id
struct IndexOfId
{
    const std::int64_t* id;
    std::int64_t wanted;
    SPH_HD std::uint64_t operator()(std::size_t i) const
    {
        return id[i] == wanted ? std::uint64_t(i) : HealthSummary::noFault;
    }
};

struct MinOf
{
    SPH_HD std::uint64_t operator()(std::uint64_t a, std::uint64_t b) const { return a < b ? a : b; }
};
}

template <class Exec>
class SphEngine final : public ParticleEngine
{
public:
    SphEngine(const SolverSettings& settings, const ParticleFields& initial)
        : settings_(settings),
          grid_(Vec3(real(settings.domainMin.x), real(settings.domainMin.y), real(settings.domainMin.z)),
                Vec3(real(settings.domainMax.x), real(settings.domainMax.y), real(settings.domainMax.z)),
                real(settings.supportRadius()), settings.cellsPerSupport, settings.periodic)
    {
        fields_.upload(initial);
        if (hasParticles(initial, ParticleKind::solid)) solid_.emplace(settings, fields_, grid_.minimumImage());
        coupled_ = solid_ && weaklyCompressible() && hasParticles(initial, ParticleKind::fluid);
        wallContact_ = solid_ && settings.solid.wallContact && hasParticles(initial, ParticleKind::wall);
        if (coupled_)
        {
            fields_.template add<real>(fieldName::structureAcceleration, 3);
            fields_.template add<real>(fieldName::fluidForce, 3);
        }
        resizeWorkArrays();
        const double margin = 1e-3 * settings.dp;
        box_ = {{real(settings.domainMin.x - margin), real(settings.domainMin.y - margin),
                 real(settings.domainMin.z - margin)},
                {real(settings.domainMax.x + margin), real(settings.domainMax.y + margin),
                 real(settings.domainMax.z + margin)},
                settings.periodic};
        const double inf = std::numeric_limits<double>::infinity();
        const double waveSpeed = std::max(settings.fluidMaterial >= 0 ? settings.fluid().c0 : 0.0,
                                          solid_ ? settings.maxSolidWaveSpeed() : 0.0);
        speedLimit_ = waveSpeed > 0 ? 100 * waveSpeed : inf;
        densityLow_ = settings.fluidMaterial >= 0 ? 0.5 * settings.fluid().rho0 : -inf;
        densityHigh_ = settings.fluidMaterial >= 0 ? 2 * settings.fluid().rho0 : inf;
    }

    std::string backend() const override { return Exec::name; }
    std::string description() const override { return Exec::description(); }
    std::size_t particleCount() const override { return fields_.count(); }
    std::size_t deviceBytes() const override
    {
        return fields_.deviceBytes() + grid_.deviceBytes() + start_.bytes() + velocityStart_.bytes() +
               densityStart_.bytes() + acceleration_.bytes() + densityRate_.bytes() + viscousStress_.bytes() +
               noSlipVelocity_.bytes() + cellHasFluid_.bytes() + cellScratch_.bytes() + cellNearFluid_.bytes() +
               flags_.bytes() + nearBoundary_.bytes() +
               fluidList_.bytes() + nearBoundaryList_.bytes() + keep_.bytes() +
               structurePressure_.bytes() + structureDensity_.bytes() + structureMass_.bytes() +
               fluidForceAtN_.bytes() + contactNormals_.bytes() + (solid_ ? solid_->bytes() : 0);
    }

    void setTime(double t) override { time_ = t; }
    void setSolidSubSteps(int perHalfStep) override { solidSubSteps_ = std::max(1, perHalfStep); }

    void step(double deltaT) override
    {
        using namespace engineDetail;
        removeParticlesOutsideDomain();
        const std::size_t n = fields_.count();
        timed("neighbourSearch", [&] {
            if (settings_.periodic) wrapIntoPeriod();
            // the water first (by cell), then the rest (by cell): the passes
            // that read only the water around a particle
            // (forEachLeadingNeighbour) skip the rest
            const CellIndex* order = grid_.build(fields_.template get<real>(fieldName::position, 0),
                                                 fields_.template get<real>(fieldName::position, 1),
                                                 fields_.template get<real>(fieldName::position, 2), n,
                                                 fields_.template get<std::int8_t>(fieldName::kind),
                                                 std::int8_t(ParticleKind::fluid));
            fields_.reorder(order);
        });
        if (solid_) timed("solidLists", [&] { solid_->afterSort(fields_); });
        if (solid_ && !solidAudit_.started) startSolidEnergyAudit();
        const MotionView m = motion();
        const StartView s = startView();
        const RateView r = rates();
        if (weaklyCompressible()) selectParticles(m, r);
        if (weaklyCompressible() && !fluidAudit_.started) startFluidEnergyAudit();
        if (wallContact_) findWallContacts(m);
        const FluidPredictorCorrector scheme{real(deltaT)};
        const bool subCycled = subCycling();
        timed("integration", [&] {
            Exec::forEach(n, SaveStart{m, s});
            if (solid_ && !subCycled) solid_->saveStart(fields_);
        });
        for (const bool corrector : {false, true})
        {
            // rates at n (predictor) and at n+1/2 (corrector), Algorithm 1 steps 3-5
            const double t = corrector ? time_ + 0.5 * deltaT : time_;
            evaluateRates(m, r, t, !subCycled);
            if (wallContact_ && !subCycled) constrainWallContacts(r);
            if (subCycled)
            {
                timed("integration", [&] {
                    const fluidPasses::OverList<AdvanceHalfStep> fluid{fluidList_.data(), {m, s, r, scheme, corrector}};
                    Exec::forEach(fluidCount_, fluid);
                });
                timed("solidSubSteps", [&] { subCycleSolid(m, s, r, t, 0.5 * deltaT, corrector); });
                continue;
            }
            timed("integration", [&] {
                Exec::forEach(n, AdvanceHalfStep{m, s, r, scheme, corrector});
                if (solid_) solid_->advance(fields_, startVelocity(s), r.ax, r.ay, r.az, deltaT, corrector);
            });
        }
        if (weaklyCompressible())
        {
            // pressure of the final density, so a written state is consistent
            const Material& water = settings_.fluid();
            const fluidPasses::StateView sv{grid_.view(), m.x, m.y, m.z, m.vx, m.vy, m.vz, nullptr, m.rho,
                                            fields_.template get<real>(fieldName::pressure), m.kind};
            timed("equationOfState", [&] {
                Exec::forEach(n, fluidPasses::FluidEos{sv, TaitEos(real(water.rho0), real(water.c0))});
            });
        }
        if (solid_ && subCycled) solid_->updatePressure(fields_);
        else if (solid_) timed("fracture", [&] { solid_->finishStep(fields_); });
        time_ += deltaT;
        checked_ = false;
        timed("healthCheck", [&] {
            checkHealth();
            const double waterPower = solid_ ? auditSolidEnergy(deltaT) : 0;
            if (weaklyCompressible()) auditFluidEnergy(deltaT, waterPower);
        });
    }

    std::optional<ParticleFault> fault() override
    {
        if (!checked_) checkHealth();
        if (health_.fault != engineDetail::HealthSummary::noFault) return describeFault(health_.fault);
        for (const EnergyAudit* a : {&solidAudit_, &fluidAudit_})
            if (a->fault != EnergyAudit::noFault) return describeFault(a->fault);
        return std::nullopt;
    }

    RemovedParticles takeRemoved() override
    {
        const RemovedParticles r = removed_;
        removed_ = RemovedParticles{};
        return r;
    }

    double maxSpeed() override
    {
        if (!checked_) checkHealth();
        return std::sqrt(double(health_.speed2));
    }

    double maxFluidDensity() override
    {
        if (!checked_) checkHealth();
        return double(health_.fluidDensity);
    }

    void download(ParticleFields& host) override { fields_.download(host); }
    void download(ParticleFields& host, const std::vector<std::string>& names) override { fields_.download(host, names); }

    EnergyAuditMargins energyAuditMargins() const override
    {
        return {solidAudit_.largest, solidAudit_.largestAt, fluidAudit_.largest, fluidAudit_.largestAt};
    }

    void enableTimings(bool on) override { timing_ = on; timings_.clear(); }
    const StageTimings& timings() const override { return timings_; }

private:
    // the work arrays of the step, sized for the current particle count
    void resizeWorkArrays()
    {
        const std::size_t n = fields_.count();
        for (auto* a : {&start_, &velocityStart_}) a->resize(3 * n);
        densityStart_.resize(n);
        acceleration_.resize(3 * n);
        densityRate_.resize(n);
        if (settings_.fluidModel == FluidModel::weaklyCompressible && settings_.viscous)
        {
            viscousStress_.resize(6 * n);
            noSlipVelocity_.resize(3 * n);
        }
        if (coupled_)
            for (auto* a : {&structurePressure_, &structureDensity_, &structureMass_}) a->resize(n);
    }

    // The fused health reduction over the current state (one pass, one small
    // result to the host): fault key, largest |v|^2, particles outside the box.
    void checkHealth()
    {
        const engineDetail::MotionView m = motion();
        const engineDetail::CheckHealth check{
            m.x, m.y, m.z, m.vx, m.vy, m.vz, m.rho, fields_.template get<real>(fieldName::pressure), m.kind,
            fields_.has(fieldName::id) ? fields_.template get<std::int64_t>(fieldName::id) : nullptr, box_,
            real(speedLimit_ * speedLimit_), real(densityLow_), real(densityHigh_)};
        health_ = Exec::transformReduce(fields_.count(), check, engineDetail::HealthSummary{},
                                        engineDetail::CombineHealth{});
        checked_ = true;
    }

    // Start of a step: the particles outside the domain box (counted by the
    // last health check) are dropped from every field, so the neighbour grid
    // never sees them.
    void removeParticlesOutsideDomain()
    {
        if (!checked_) checkHealth();
        RemovedParticles now;
        for (int k = 0; k < numParticleKinds; ++k) now.byKind[k] = health_.outside[k];
        if (now.total() == 0) return;
        timed("removeParticles", [&] {
            const engineDetail::MotionView m = motion();
            keep_.resize(fields_.count());
            Exec::forEach(fields_.count(), engineDetail::MarkInside{m.x, m.y, m.z, box_, keep_.data()});
            if (fluidAudit_.started && now.byKind[int(ParticleKind::fluid)] > 0)
            {
                const fluidPasses::FluidEnergySummary e = Exec::transformReduce(
                    fields_.count(), fluidPasses::LeavingFluidEnergy{fluidEnergyTerms(), m.kind, keep_.data()},
                    fluidPasses::FluidEnergySummary{}, fluidPasses::CombineFluidEnergy{});
                fluidAudit_.reference -= e.kinetic + e.potential;  // energyAudit.H
            }
            fields_.compact(keep_.data());
            resizeWorkArrays();
        });
        removed_ += now;
        checked_ = false;
    }

    void wrapIntoPeriod()
    {
        const engineDetail::MotionView m = motion();
        const GridView& g = grid_.view();
        Exec::forEach(fields_.count(),
                      engineDetail::WrapIntoPeriod{m.x, m.y, m.z, m.kind,
                                                   {g.axis[0].origin, g.axis[1].origin, g.axis[2].origin},
                                                   {g.axis[0].period, g.axis[1].period, g.axis[2].period}});
    }

    template <class T> T valueAt(const T* p, std::size_t i) const
    {
        T v{};
        Exec::toHost(&v, p + i, 1);
        return v;
    }

    // The solid's energy audit (energyAudit.H): K <= 2 (E0 + int P dt) + floor,
    // P the power of gravity, traction zones and water on the solid; floor
    // 1/2 M (1e-4 c_L)^2, M the solid's mass. Returns the water's part of P.
    void startSolidEnergyAudit()
    {
        const solidPasses::SolidEnergySummary e = solid_->energy(fields_, time_, nullptr, true);
        const double c = 1e-4 * settings_.maxSolidWaveSpeed();
        solidAudit_.start(e.kinetic + e.elastic, e.power, 0.5 * e.mass * c * c);
    }

    double auditSolidEnergy(double deltaT)
    {
        const solidPasses::SolidEnergySummary e =
            solid_->energy(fields_, time_, coupled_ ? fields_.template get<real>(fieldName::fluidForce) : nullptr, false);
        solidAudit_.integrate(e.power, deltaT);
        solidAudit_.given = solidAudit_.reference + solidAudit_.work;
        judge(solidAudit_, e.kinetic, FaultField::solidEnergy, [&] { return solid_->fastest(fields_); });
        return e.water;
    }

    // The fluid's energy audit (energyAudit.H): K <= 2 (K0 + Phi0 - Phi -
    // int P_w dt) + floor, Phi the gravitational and compression energy, P_w
    // the power of the water on the structure; floor 1/2 M (1e-3 c0)^2, M the
    // fluid's mass: an rms speed of 1e-3 c0, about 1 % of the flow's speed
    // scale c0 / 10. The walls of eqs. (9)-(10) do work on the water that no
    // energy accounts for (the start transient of water at rest, 3e-4 c0 in
    // the tank); the floor lets it pass. Summed over the fluid list of the
    // step (valid from the sort to the end of the step).
    fluidPasses::FluidEnergyTerms fluidEnergyTerms()
    {
        const engineDetail::MotionView m = motion();
        const Material& water = settings_.fluid();
        // the corner of the domain box where Phi is lowest, so Phi >= 0
        const Vec3T<double>&g = settings_.gravity, &lo = settings_.domainMin, &hi = settings_.domainMax;
        const Vec3T<double> datum(g.x < 0 ? lo.x : hi.x, g.y < 0 ? lo.y : hi.y, g.z < 0 ? lo.z : hi.z);
        return {fluidList_.data(), m.x, m.y, m.z, m.vx, m.vy, m.vz, fields_.template get<real>(fieldName::mass),
                m.rho, TaitEos(real(water.rho0), real(water.c0)), settings_.gravity, datum};
    }

    fluidPasses::FluidEnergySummary fluidEnergy()
    {
        return Exec::transformReduce(fluidCount_, fluidEnergyTerms(), fluidPasses::FluidEnergySummary{},
                                     fluidPasses::CombineFluidEnergy{});
    }

    void startFluidEnergyAudit()
    {
        const fluidPasses::FluidEnergySummary e = fluidEnergy();
        const double c = 1e-3 * settings_.fluid().c0;
        fluidAudit_.start(e.kinetic + e.potential, 0, 0.5 * e.mass * c * c);
    }

    void auditFluidEnergy(double deltaT, double waterPower)
    {
        const fluidPasses::FluidEnergySummary e = fluidEnergy();
        fluidAudit_.integrate(waterPower, deltaT);
        fluidAudit_.given = fluidAudit_.reference - e.potential - fluidAudit_.work;
        judge(fluidAudit_, e.kinetic, FaultField::fluidEnergy, [&] {
            const engineDetail::MotionView m = motion();
            return std::size_t(Exec::transformReduce(fluidCount_, fluidPasses::FluidSpeed{fluidList_.data(), m.vx, m.vy, m.vz},
                                                     FastestParticle{}, FasterOf{})
                                   .index);
        });
    }

    // the audit's verdict on the kinetic energy K of the new state; a fault
    // names the particle fastest() returns
    template <class Fastest> void judge(EnergyAudit& audit, double K, FaultField field, Fastest fastest)
    {
        audit.fault = EnergyAudit::noFault;
        if (!audit.exceeded(K, time_)) return;
        const std::size_t i = fastest();
        const std::uint64_t id = fields_.has(fieldName::id)
                                     ? std::uint64_t(valueAt(fields_.template get<std::int64_t>(fieldName::id), i))
                                     : std::uint64_t(i);
        audit.fault = (id << 3) | std::uint64_t(field);
    }

    // the host description of the particle a fault key names
    ParticleFault describeFault(std::uint64_t key)
    {
        using namespace engineDetail;
        ParticleFault f;
        f.field = FaultField(key & 7);
        f.id = std::int64_t(key >> 3);
        std::size_t i = std::size_t(f.id);
        if (fields_.has(fieldName::id))
            i = std::size_t(Exec::transformReduce(fields_.count(),
                                                  IndexOfId{fields_.template get<std::int64_t>(fieldName::id), f.id},
                                                  HealthSummary::noFault, MinOf{}));
        const MotionView m = motion();
        f.kind = ParticleKind(valueAt(m.kind, i));
        if (fields_.has(fieldName::body)) f.body = valueAt(fields_.template get<std::int32_t>(fieldName::body), i);
        f.position = Vec3T<double>(valueAt(m.x, i), valueAt(m.y, i), valueAt(m.z, i));
        f.velocity = Vec3T<double>(valueAt(m.vx, i), valueAt(m.vy, i), valueAt(m.vz, i));
        f.density = valueAt(m.rho, i);
        f.pressure = valueAt(fields_.template get<real>(fieldName::pressure), i);
        f.speedLimit = speedLimit_;
        const EnergyAudit& audit = f.field == FaultField::fluidEnergy ? fluidAudit_ : solidAudit_;
        f.auditKineticEnergy = audit.kinetic;
        f.auditGivenEnergy = audit.given;
        f.energyAuditFactor = EnergyAudit::factor;
        f.densityLow = densityLow_;
        f.densityHigh = densityHigh_;
        return f;
    }

    engineDetail::MotionView motion()
    {
        const char* pos = fieldName::position;
        const char* vel = fieldName::velocity;
        return {fields_.template get<real>(pos, 0), fields_.template get<real>(pos, 1),
                fields_.template get<real>(pos, 2), fields_.template get<real>(vel, 0),
                fields_.template get<real>(vel, 1), fields_.template get<real>(vel, 2),
                fields_.template get<real>(fieldName::density),
                fields_.template get<std::int8_t>(fieldName::kind),
                fields_.template get<std::int32_t>(fieldName::tag)};
    }
    engineDetail::StartView startView()
    {
        const std::size_t n = fields_.count();
        return {start_.data(), start_.data() + n, start_.data() + 2 * n, velocityStart_.data(),
                velocityStart_.data() + n, velocityStart_.data() + 2 * n, densityStart_.data()};
    }
    static std::array<const real*, 3> startVelocity(const engineDetail::StartView& s) { return {s.vx, s.vy, s.vz}; }
    engineDetail::RateView rates()
    {
        const std::size_t n = fields_.count();
        return {acceleration_.data(), acceleration_.data() + n, acceleration_.data() + 2 * n, densityRate_.data()};
    }

    bool weaklyCompressible() const
    {
        return settings_.hasWater();
    }

    fluidPasses::StateView stateView(const engineDetail::MotionView& m)
    {
        fluidPasses::StructureBoundaryView structure{};
        if (coupled_)
            structure = {structurePressure_.data(), structureDensity_.data(), structureMass_.data(),
                         fields_.template get<real>(fieldName::structureAcceleration), fields_.count()};
        return {grid_.view(), m.x, m.y, m.z, m.vx, m.vy, m.vz, fields_.template get<real>(fieldName::mass), m.rho,
                fields_.template get<real>(fieldName::pressure), m.kind, structure};
    }

    // After the sort: the fluid list and the list of walls and structure
    // particles with fluid around them (fluidRates.H), and the state of
    // everything that no pass visits.
    void selectParticles(const engineDetail::MotionView& m, const engineDetail::RateView& r)
    {
        using namespace fluidPasses;
        timed("selectParticles", [&] {
            const std::size_t n = fields_.count();
            const GridView grid = grid_.view();
            cellHasFluid_.growTo(grid_.cellCount());
            cellScratch_.growTo(grid_.cellCount());
            cellNearFluid_.growTo(grid_.cellCount());
            flags_.resize(n + 1);
            nearBoundary_.resize(n);
            grid_.markLeadingCells(cellHasFluid_.data());  // the cells that hold water
            grid_.spreadCellMarks(cellHasFluid_.data(), cellScratch_.data(), cellNearFluid_.data());
            Exec::forEach(n, FlagFluid{m.kind, flags_.data()});
            fluidCount_ = flaggedIndices(flags_, n, fluidList_);
            Exec::forEach(n, FlagNearBoundary{grid, m.x, m.y, m.z, m.kind, cellNearFluid_.data(), nearBoundary_.data(),
                                              flags_.data()});
            nearBoundaryCount_ = flaggedIndices(flags_, n, nearBoundaryList_);
            Exec::forEach(n, ResetNonFluid{stateView(m), nearBoundary_.data(), real(settings_.fluid().rho0),
                                           settings_.viscous ? noSlipVelocity_.data() : nullptr, n, r.ax, r.ay,
                                           r.az, r.drho});
        });
    }

    // rates of the current (start or predicted) state at time t. Without the
    // weakly compressible fluid: free fall, then the solid's rates overwrite
    // those of solid particles. With it: the solid's rates first (solid
    // particles only; not when sub-cycled, whose sub-steps evaluate their
    // own), then the fluid's (fluid particles only), which in a coupled scene
    // add the water's force to the structure (eq. 24).
    void evaluateRates(const engineDetail::MotionView& m, const engineDetail::RateView& r, double t, bool solidRates)
    {
        const Vec3T<double>& g = settings_.gravity;
        if (!weaklyCompressible())
            timed("rates", [&] {
                Exec::forEach(fields_.count(), engineDetail::GravityRates{m.kind, r, real(g.x), real(g.y), real(g.z)});
            });
        if (solid_ && solidRates) timed("solidRates", [&] { solid_->rates(fields_, r.ax, r.ay, r.az, r.drho, t); });
        if (weaklyCompressible())
            switch (settings_.densityDiffusion)
            {
                case DensityDiffusion::none: fluidRates<DensityDiffusion::none>(m, r); break;
                case DensityDiffusion::molteniColagrossi: fluidRates<DensityDiffusion::molteniColagrossi>(m, r); break;
                case DensityDiffusion::fourtakas: fluidRates<DensityDiffusion::fourtakas>(m, r); break;
            }
    }

    static bool hasParticles(const ParticleFields& initial, ParticleKind k)
    {
        const std::int8_t* kind = initial.get<std::int8_t>(fieldName::kind);
        for (std::size_t i = 0; i < initial.count(); ++i)
            if (kind[i] == std::int8_t(k)) return true;
        return false;
    }

    template <DensityDiffusion Diffusion>
    void fluidRates(const engineDetail::MotionView& m, const engineDetail::RateView& r)
    {
        if (settings_.viscous) fluidRates<Diffusion, true>(m, r);
        else fluidRates<Diffusion, false>(m, r);
    }

    template <DensityDiffusion Diffusion, bool Viscous>
    void fluidRates(const engineDetail::MotionView& m, const engineDetail::RateView& r)
    {
        if (settings_.artificialViscosity) fluidRates<Diffusion, Viscous, true>(m, r);
        else fluidRates<Diffusion, Viscous, false>(m, r);
    }

    // Algorithm 1 steps 3-4 for the weakly compressible fluid (fluidRates.H)
    template <DensityDiffusion Diffusion, bool Viscous, bool ArtificialVisc>
    void fluidRates(const engineDetail::MotionView& m, const engineDetail::RateView& r)
    {
        using namespace fluidPasses;
        const std::size_t n = fields_.count();
        const Material& water = settings_.fluid();
        const TaitEos eos(real(water.rho0), real(water.c0));
        const WendlandC2 kernel(real(settings_.h()));
        const Vec3 g(real(settings_.gravity.x), real(settings_.gravity.y), real(settings_.gravity.z));
        const StateView s = stateView(m);
        const ViscousView visc{viscousStress_.data(), noSlipVelocity_.data(), n};
        const std::size_t nFluid = fluidCount_, nWall = nearBoundaryCount_;
        timed("equationOfState", [&] { Exec::forEach(n, FluidEos{s, eos}); });
        timed("wallExtrapolation", [&] {
            const WallExtrapolation pass{s, kernel, GeneralizedWall{eos, g}, Viscous ? visc.noSlip : nullptr, n};
            Exec::forEach(nWall, OverList<WallExtrapolation>{nearBoundaryList_.data(), pass});
        });
        if constexpr (Viscous)
            timed("velocityGradient", [&] {
                const VelocityGradient pass{s, visc, kernel, real(water.mu)};
                Exec::forEach(nFluid, OverList<VelocityGradient>{fluidList_.data(), pass});
                Exec::forEach(nWall, OverList<VelocityGradient>{nearBoundaryList_.data(), pass});
            });
        const ContinuityPair<Diffusion> continuity(eos, kernel.h, real(settings_.delta), g);
        const FluidMomentumPairT<real, ArtificialVisc, Viscous> momentum{
            ArtificialViscosity(eos, kernel.h, real(settings_.beta1), real(settings_.beta2))};
        timed("fluidRates", [&] {
            using Pass = FluidRates<Diffusion, Viscous, ArtificialVisc>;
            const Pass pass{s, visc, kernel, continuity, momentum, g, r.ax, r.ay, r.az, r.drho};
            Exec::forEach(nFluid, OverList<Pass>{fluidList_.data(), pass});
        });
        if (coupled_)
            timed("structureLoads", [&] {
                const StructureLoads<ArtificialVisc> pass{
                    s, kernel, typename StructureLoads<ArtificialVisc>::Pair{momentum.artificialViscosity},
                    solid_->list(), nearBoundary_.data(), structureForce(r),
                    fields_.template get<real>(fieldName::fluidForce)};
                Exec::forEach(solid_->solidCount(), pass);
            });
    }

    fluidPasses::ApplyStructureForce structureForce(const engineDetail::RateView& r)
    {
        return {fields_.template get<std::int32_t>(fieldName::tag), r.ax, r.ay, r.az,
                fields_.template get<real>(fieldName::structureAcceleration), fields_.count()};
    }

    // the solid-wall contact (wallContactPass.H): normals and start velocities
    void findWallContacts(const engineDetail::MotionView& m)
    {
        timed("wallContact", [&] {
            contactNormals_.resize(3 * solid_->solidCount());
            const FindWallContacts pass{grid_.view(), m.x, m.y, m.z, m.vx, m.vy, m.vz, m.kind, m.tag, solid_->list(),
                                        WendlandC2(real(settings_.h())), WallNoPenetration{real(settings_.dp)},
                                        contactNormals()};
            Exec::forEach(solid_->solidCount(), pass);
        });
    }

    void constrainWallContacts(const engineDetail::RateView& r)
    {
        timed("wallContact", [&] {
            real* structureAcceleration =
                coupled_ ? fields_.template get<real>(fieldName::structureAcceleration) : nullptr;
            Exec::forEach(solid_->solidCount(), ConstrainAcceleration{solid_->list(), r.ax, r.ay, r.az, contactNormals(),
                                                                      structureAcceleration, fields_.count()});
        });
    }

    ContactNormals contactNormals() { return {contactNormals_.data(), solid_->solidCount()}; }

    bool subCycling() const { return solid_ && settings_.solid.subCycling && weaklyCompressible(); }

    // Solid sub-cycling (sphSchemes solid { subCycling { type heldFluidForce; } },
    // not in the paper): the solid particles cover the half step [t0, t0 +
    // span] of the water with solidSubSteps_ steps of Algorithm 1 of their own,
    // each with its own start state, rates and fracture update, the water's
    // force held (HeldFluidForce: f^n in the first half, 2 f^{n+1/2} - f^n in
    // the second). The water sees the structure at n + 1/2 in the corrector as
    // in the single-step scheme; the last sub-step's acceleration is the
    // structure acceleration of its next eq. (9).
    void subCycleSolid(const engineDetail::MotionView& m, const engineDetail::StartView& s,
                       const engineDetail::RateView& r, double t0, double span, bool secondHalf)
    {
        using namespace engineDetail;
        using fluidPasses::OverList;
        const std::size_t count = solid_->solidCount();
        const CellIndex* list = solid_->list();
        const std::size_t n = fields_.count();
        if (coupled_ && !secondHalf)
        {
            fluidForceAtN_.resize(3 * count);
            Exec::forEach(count, fluidPasses::SaveFluidForce{list, fields_.template get<real>(fieldName::fluidForce),
                                                             fluidForceAtN_.data(), n, count});
        }
        const double hs = span / solidSubSteps_;
        const FluidPredictorCorrector scheme{real(hs)};
        for (int j = 0; j < solidSubSteps_; ++j)
        {
            Exec::forEach(count, OverList<SaveStart>{list, {m, s}});
            solid_->saveStart(fields_);
            for (const bool corrector : {false, true})
            {
                solid_->rates(fields_, r.ax, r.ay, r.az, r.drho, t0 + (j + (corrector ? 0.5 : 0.0)) * hs);
                if (coupled_)
                    Exec::forEach(count, fluidPasses::HeldFluidForce{
                                             list, fields_.template get<real>(fieldName::mass),
                                             fields_.template get<real>(fieldName::fluidForce),
                                             secondHalf ? fluidForceAtN_.data() : nullptr, structureForce(r), count});
                if (wallContact_) constrainWallContacts(r);
                Exec::forEach(count, OverList<AdvanceHalfStep>{list, {m, s, r, scheme, corrector}});
                solid_->advance(fields_, startVelocity(s), r.ax, r.ay, r.az, hs, corrector);
            }
            solid_->breakSprings(fields_);
        }
    }

    template <class F> void timed(const char* stage, F&& f)
    {
        if (!timing_) { f(); return; }
        Exec::synchronize();
        const auto t0 = std::chrono::steady_clock::now();
        f();
        Exec::synchronize();
        timings_.add(stage, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }

    SolverSettings settings_;
    DeviceFields<Exec> fields_;
    NeighbourGrid<Exec> grid_;
    DeviceArray<real, Exec> start_, velocityStart_, densityStart_, acceleration_, densityRate_;
    DeviceArray<real, Exec> viscousStress_, noSlipVelocity_;  // only with the viscous term
    // the particles the fluid passes visit (selectParticles)
    DeviceArray<std::uint8_t, Exec> cellHasFluid_, cellScratch_, cellNearFluid_, nearBoundary_;
    DeviceArray<CellIndex, Exec> flags_, fluidList_, nearBoundaryList_;  // flags_: scan scratch of the lists
    // the boundary state of structure particles seen by the water (coupled scenes only)
    bool coupled_ = false;
    bool wallContact_ = false;  // solid-wall contact (solid/wallContact.H), with solids and walls only
    DeviceArray<real, Exec> contactNormals_;  // per solid particle, list-indexed (wallContactPass.H)
    DeviceArray<real, Exec> structurePressure_, structureDensity_, structureMass_;
    std::size_t fluidCount_ = 0, nearBoundaryCount_ = 0;
    // health check and removal (ParticleEngine::step's rule)
    engineDetail::DomainBox box_{};
    double speedLimit_ = 0, densityLow_ = 0, densityHigh_ = 0;
    engineDetail::HealthSummary health_;
    bool checked_ = false;  // health_ describes the current state
    DeviceArray<std::uint32_t, Exec> keep_;
    RemovedParticles removed_;
    bool timing_ = false;
    StageTimings timings_;
    std::optional<SolidModel<Exec>> solid_;  // only with solid particles
    int solidSubSteps_ = 1;                  // per half step, when sub-cycled
    DeviceArray<real, Exec> fluidForceAtN_;  // f^n in solid-list order, when sub-cycled
    double time_ = 0;                        // of the current state (traction ramp)
    EnergyAudit solidAudit_, fluidAudit_;  // energyAudit.H
};
}
