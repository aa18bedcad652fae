#include "solverRun.H"
#include "particleGeneration/periodicAxes.H"
#include "caseIO/stateFile.H"
#include "caseIO/timeDirectories.H"
#include "caseIO/xdmfSeries.H"
#include "energyAudit.H"
#include "fluid/taitEos.H"
#include "fluid/timeStepLimits.H"
#include "particleEngine.H"
#include "sampling/solverFunctions.H"
#include "solverSettings.H"
#include "timeControl.H"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <deque>
#include <map>
#include <filesystem>
#include <limits>

namespace sph
{
namespace
{
// SIGINT/SIGTERM ask the time loop to write the current state and stop; a
// second one ends the process at once (the handler restores the default).
volatile std::sig_atomic_t stopSignal = 0;
extern "C" void onStopSignal(int sig)
{
    stopSignal = sig;
    std::signal(sig, SIG_DFL);
}

const char* signalName(int sig) { return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "signal"; }

// Installs the stop handlers for its lifetime.
class StopSignals
{
public:
    StopSignals()
    {
        stopSignal = 0;
        previousInt_ = std::signal(SIGINT, onStopSignal);
        previousTerm_ = std::signal(SIGTERM, onStopSignal);
    }
    ~StopSignals()
    {
        std::signal(SIGINT, previousInt_);
        std::signal(SIGTERM, previousTerm_);
    }
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

private:
    void (*previousInt_)(int);
    void (*previousTerm_)(int);
};

// seconds of wall time between two progress lines (the first step and the
// last one are always reported)
constexpr double progressInterval = 2.0;

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// the time folder the run starts from
std::pair<double, std::string> startingTime(const TimeControl& tc, const std::string& caseDir)
{
    const auto times = listTimes(caseDir);
    if (times.empty())
        throw FatalError("No initial state", "case '" + caseDir + "' has no time folder with " + stateFileName +
                         "; run blockParticles first");
    switch (tc.startFrom)
    {
        case StartFrom::latestTime: return times.back();
        case StartFrom::firstTime: return times.front();
        case StartFrom::startTime:
            for (const auto& t : times)
                if (std::abs(t.first - tc.startTime) <= 1e-12 * std::max(1.0, std::abs(tc.startTime))) return t;
            throw FatalError("No initial state", "startFrom startTime: there is no time folder " +
                             timeName(tc.startTime, tc.timePrecision) + " with " + stateFileName + " in '" +
                             caseDir + "'");
    }
    return times.back();
}

// With a fixed step the time is anchor + (index - anchor index) deltaT rather
// than a running sum: it does not drift (100 steps of 0.001 end at 0.1, not
// 0.10000000000000007), and since the anchor is kept in the state files while
// deltaT stays the same, a restarted run computes the very same times.
struct TimeAnchor
{
    double time;
    long index;
    double deltaT;
};

TimeAnchor readAnchor(const StateMetadata& meta, double deltaT)
{
    const auto& a = meta.attributes;
    const auto t = a.find("timeAnchor"), i = a.find("timeAnchorIndex"), d = a.find("timeAnchorDeltaT");
    if (t != a.end() && i != a.end() && d != a.end() && std::stod(d->second) == deltaT)
        return {std::stod(t->second), std::stol(i->second), deltaT};
    return {meta.time, meta.timeIndex, deltaT};
}

std::string exactText(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

// purgeWrite as in OpenFOAM: of the times this run wrote, only the newest
// purgeWrite are kept; times that were there before the run are never removed.
class WrittenTimes
{
public:
    WrittenTimes(const std::string& caseDir, int keep) : caseDir_(caseDir), keep_(keep) {}
    void add(const std::string& name)
    {
        if (keep_ <= 0) return;
        names_.push_back(name);
        while (names_.size() > std::size_t(keep_))
        {
            std::error_code ec;
            std::filesystem::remove_all(std::filesystem::path(caseDir_) / names_.front(), ec);
            if (ec)
                throw FatalError("Cannot purge time", "purgeWrite: removing time folder '" + names_.front() +
                                 "' of case '" + caseDir_ + "' failed: " + ec.message());
            names_.pop_front();
        }
    }

private:
    std::string caseDir_;
    int keep_;
    std::deque<std::string> names_;
};

// The time on disk that a failed run can restart from.
struct GoodState
{
    std::string name;
    long index;
};

// The physics modules add the fields they keep (e.g. the solid's stresses) to
// a state that lacks them, the first start from blockParticles' state: that
// state is rewritten once with them (zero or initial values, same attributes),
// so every written time of a case has the same fields for ParaView and probeHistory.
void completeStartState(ParticleEngine& engine, const ParticleFields& initial, const StateMetadata& meta,
                        const std::string& path)
{
    ParticleFields host;
    engine.download(host);
    if (host.fields().size() == initial.fields().size()) return;
    std::string added;
    for (const FieldArray& f : host.fields())
        if (!initial.has(f.name)) added += (added.empty() ? "" : " ") + f.name;
    writeState(path, host, meta);
    std::printf("Added the fields (%s) to %s\n", added.c_str(), path.c_str());
}

// returns the name of the time written
// The attributes of the start state that describe the case rather than the
// time (the bodies table, dp, ... of blockParticles): every written state
// carries them, so post-processing can read any time on its own.
std::map<std::string, std::string> caseAttributes(const StateMetadata& start)
{
    std::map<std::string, std::string> a = start.attributes;
    for (const char* perTime : {"precision", "backend", "application", "timeAnchor", "timeAnchorIndex",
                                "timeAnchorDeltaT"})
        a.erase(perTime);
    return a;
}

std::string writeTime(ParticleEngine& engine, const std::string& caseDir, const TimeControl& tc, double t,
                      long index, double dt, const TimeAnchor* anchor, WrittenTimes& written,
                      const std::map<std::string, std::string>& caseAttrs)
{
    ParticleFields host;
    engine.download(host);
    StateMetadata meta;
    meta.attributes = caseAttrs;
    meta.time = t;
    meta.timeIndex = index;
    meta.deltaT = dt;
    meta.attributes["precision"] = sizeof(real) == 4 ? "single" : "double";
    meta.attributes["backend"] = engine.backend();
    meta.attributes["application"] = "sphFsiFoam";
    if (anchor)
    {
        meta.attributes["timeAnchor"] = exactText(anchor->time);
        meta.attributes["timeAnchorIndex"] = std::to_string(anchor->index);
        meta.attributes["timeAnchorDeltaT"] = exactText(anchor->deltaT);
    }
    const std::string name = timeName(t, tc.timePrecision);
    std::filesystem::create_directories(caseDir + "/" + name);
    writeState(stateFilePath(caseDir, name), host, meta);
    written.add(name);
    writeXdmfSeries(caseDir, xdmfFileName(caseDir));
    std::printf("    writing time %s (%zu particles)\n", name.c_str(), host.count());
    std::fflush(stdout);
    return name;
}

// The engine's current state as the in-loop samplers see it: the fields they
// read (only those leave the device), the case attributes (bodies, dp, ...) and the time.
SampledState currentState(ParticleEngine& engine, const SolverFunctions& functions, const std::string& caseDir,
                          double t, const std::string& name, const std::map<std::string, std::string>& caseAttrs)
{
    SampledState s;
    engine.download(s.fields, functions.sampledFields());
    s.caseDir = caseDir;
    s.time = t;
    s.timeName = name;
    s.path = "the solver's state at t = " + exactText(t);
    s.meta.attributes = caseAttrs;
    s.meta.time = t;
    return s;
}

std::string vectorText(const Vec3T<double>& v)
{
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%.6g %.6g %.6g)", v.x, v.y, v.z);
    return buf;
}

// "particle id 7 (fluid, body 0) has a non-finite velocity (nan 0 1) at position (...)"
std::string faultText(const ParticleFault& f)
{
    char buf[1024];
    const std::string v = vectorText(f.velocity);
    switch (f.field)
    {
        case FaultField::position: std::snprintf(buf, sizeof buf, "a non-finite position"); break;
        case FaultField::velocity: std::snprintf(buf, sizeof buf, "a non-finite velocity %s", v.c_str()); break;
        case FaultField::speed:
            std::snprintf(buf, sizeof buf, "a runaway speed: velocity %s, |v| = %.6g m/s above the limit %.6g m/s "
                          "(100 times the fastest wave speed: the fluid's c0 or a solid's longitudinal wave speed)",
                          v.c_str(), norm(f.velocity), f.speedLimit);
            break;
        case FaultField::density: std::snprintf(buf, sizeof buf, "a non-finite density %g", f.density); break;
        case FaultField::densityRange:
            std::snprintf(buf, sizeof buf, "a density %.6g kg/m^3 outside (%g, %g) (0.5 to 2 rho0 of the fluid)",
                          f.density, f.densityLow, f.densityHigh);
            break;
        case FaultField::pressure: std::snprintf(buf, sizeof buf, "a non-finite pressure %g", f.pressure); break;
        case FaultField::solidEnergy:
        case FaultField::fluidEnergy:
        {
            const bool solid = f.field == FaultField::solidEnergy;
            std::snprintf(buf, sizeof buf,
                          "the largest speed of the %s, velocity %s, |v| = %.6g m/s, while the %s's kinetic "
                          "energy %.6g J is above %g times the energy it was given, %.6g J (%s): the %s "
                          "gains energy from nowhere, as an unstable %s",
                          solid ? "solid" : "fluid", v.c_str(), norm(f.velocity), solid ? "solid" : "fluid",
                          f.auditKineticEnergy, f.energyAuditFactor, f.auditGivenEnergy,
                          solid ? "its kinetic and elastic energy at the start and the work of gravity, traction "
                                  "zones and water since"
                                : "its kinetic energy at the start and the gravitational and compression energy "
                                  "it has released since, less its work on the structure",
                          solid ? "solid" : "fluid", solid ? "solid does (a step above its stable limit is one cause)"
                                                           : "fluid does (one without density diffusion and "
                                                             "artificial viscosity, or above its stable step)");
            break;
        }
    }
    std::string body = f.body >= 0 ? ", body " + std::to_string(f.body) : std::string();
    return "particle id " + std::to_string(f.id) + " (" + particleKindName(f.kind) + body + ") has " + buf +
           " [field " + faultFieldName(f.field) + "] at position " + vectorText(f.position);
}

// "Energy audits (...): fluid at most 0.0312 (t = 0.1), solid ..."
void printEnergyAuditMargins(const EnergyAuditMargins& m)
{
    std::string text;
    for (const auto& [name, largest, at] : {std::tuple{"fluid", m.fluid, m.fluidTime}, std::tuple{"solid", m.solid, m.solidTime}})
    {
        if (largest < 0) continue;
        char buf[160];
        std::snprintf(buf, sizeof buf, "%s%s at most %.3g (t = %.6g)", text.empty() ? "" : ", ", name, largest, at);
        text += buf;
    }
    if (!text.empty())
        std::printf("Energy audits, kinetic energy / (%g x the energy given + floor), a run stops above 1: %s\n",
                    EnergyAudit::factor, text.c_str());
}

// The health check failed after a step: stop without writing the bad state.
[[noreturn]] void stopUnhealthy(const ParticleFault& f, long index, double t, const std::string& caseDir,
                                const GoodState& good)
{
    char when[128];
    std::snprintf(when, sizeof when, " after step %ld (t = %.9g)", index, t);
    throw FatalError("Unstable solution",
                     faultText(f) + when + ". This state was not written; the last good state is time " + good.name +
                         " (step " + std::to_string(good.index) + ", " + stateFilePath(caseDir, good.name) +
                         "), the last time written. Reduce deltaT or maxCo, or check c0 and the initial "
                         "conditions, then restart from it.");
}

void printRemoved(const RemovedParticles& now, std::size_t total)
{
    std::string kinds;
    for (int k = 0; k < numParticleKinds; ++k)
        if (now.byKind[k])
            kinds += std::string(kinds.empty() ? "" : ", ") + particleKindName(ParticleKind(k)) + " " +
                     std::to_string(now.byKind[k]);
    std::printf("    removed %zu particles that left the domain (total %zu; %s)\n", now.total(), total, kinds.c_str());
    std::fflush(stdout);
}

// The solid's acoustic limit C h / (c_L + |v|max) (c_L: the fastest solid
// material's longitudinal wave speed), the step of one solid sub-step.
double solidAcousticLimit(const SolverSettings& s, double maxSpeed, double C)
{
    return C * s.h() / (s.maxSolidWaveSpeed() + maxSpeed);
}

// The acoustic coefficient C of the run: maxCo when the step adjusts, 0.25 otherwise.
double acousticCourant(const TimeControl& tc)
{
    return tc.adjustTimeStep ? tc.maxCo : TimeStepLimitsT<double>::acousticCoefficient;
}

// The speeds of the acoustic limit in the current state: the largest particle
// speed |v|max and the water's sound speed, c0 or (courantSoundSpeed local)
// the largest local Tait sound speed c(rho_max), never below c0; 0 without water.
struct SignalSpeeds
{
    double maxSpeed = 0;
    double fluidSoundSpeed = 0;
};

SignalSpeeds signalSpeeds(const TimeControl& tc, const SolverSettings& s, ParticleEngine& engine)
{
    SignalSpeeds v{engine.maxSpeed(), s.hasWater() ? s.fluid().c0 : 0.0};
    if (s.hasWater() && tc.courantSoundSpeed == CourantSoundSpeed::local)
        v.fluidSoundSpeed = std::max(v.fluidSoundSpeed, TaitEosT<double>(s.fluid().rho0, s.fluid().c0)
                                                            .soundSpeed(engine.maxFluidDensity()));
    return v;
}

// Stability limits of the scene at the current signal speeds (fluidRates.H
// and solidPasses.H physics); +infinity where a phase or cause is absent. The
// acoustic limit takes the fastest wave: the water's sound speed or a solid's
// longitudinal wave speed sqrt((K + 4 mu/3) / rho0).
// With solid sub-cycling (only allowed with water) the acoustic limit is the
// water's, and at most the solid's times 2 maxSubSteps (solidSubSteps()).
TimeStepLimitsT<double> stepLimits(const SolverSettings& s, const SignalSpeeds& v)
{
    const double inf = std::numeric_limits<double>::infinity();
    const bool fluid = s.hasWater();
    const double solidWave = s.maxSolidWaveSpeed();
    if (!fluid && solidWave == 0) return {inf, inf, inf};
    const bool subCycled = s.solid.subCycling && solidWave > 0;
    const double c = subCycled ? v.fluidSoundSpeed : std::max(v.fluidSoundSpeed, solidWave);
    const double mu = fluid && s.viscous ? s.fluid().mu : 0.0;
    auto l = TimeStepLimitsT<double>::compute(s.h(), c, v.maxSpeed, mu, fluid ? s.fluid().rho0 : 1.0,
                                              norm(s.gravity));
    if (subCycled)
        l.acoustic = std::min(l.acoustic, 2.0 * s.solid.maxSubSteps *
                                              solidAcousticLimit(s, v.maxSpeed, TimeStepLimitsT<double>::acousticCoefficient));
    return l;
}

// Solid sub-cycling: the sub-steps per half step of deltaT, each within the
// solid's acoustic limit C h / (c_L + |v|max), C = maxCo when the step
// adjusts, 0.25 otherwise (the limits of stepLimits()); 1 without sub-cycling.
int solidSubSteps(const TimeControl& tc, const SolverSettings& s, double deltaT, double maxSpeed)
{
    if (!s.solid.subCycling || s.maxSolidWaveSpeed() == 0) return 1;
    const double limit = solidAcousticLimit(s, maxSpeed, acousticCourant(tc));
    return std::max(1, int(std::ceil(0.5 * deltaT / limit * (1 - 1e-9))));
}

// A fixed deltaT above a limit is refused before the first step.
void checkFixedDeltaT(const TimeControl& tc, const SolverSettings& s, const SignalSpeeds& v)
{
    const auto l = stepLimits(s, v);
    using L = TimeStepLimitsT<double>;
    struct Named { const char* name; double limit, coefficient; const char* formula; };
    const Named all[3] = {
        {"acoustic", l.acoustic, L::acousticCoefficient,
         s.solid.subCycling ? "C h / (c + |v|max), c: the water's sound speed, at most 2 maxSubSteps C h / (c_L + |v|max) with solid sub-cycling"
                            : "C h / (c + |v|max), c: the water's sound speed or the solid's wave speed"},
        {"viscous", l.viscous, L::viscousCoefficient, "C rho0 h^2 / mu"},
        {"body-force", l.bodyForce, L::bodyForceCoefficient, "C sqrt(h / |g|)"}};
    for (const Named& n : all)
        if (tc.deltaT > n.limit)
        {
            char buf[512];
            std::snprintf(buf, sizeof buf,
                          "deltaT %g is above the %s stability limit %.4g s (%s with C = %g, h = %g); "
                          "use deltaT %.2g or smaller, or 'adjustTimeStep yes;'",
                          tc.deltaT, n.name, n.limit, n.formula, n.coefficient, s.h(), 0.95 * n.limit);
            if (!tc.allowDeltaTAboveLimit) throw FatalError("Unstable time step", buf, tc.deltaTWhere);
            std::printf("Warning: %s (allowDeltaTAboveLimit yes: running anyway, %.3g times the limit)\n", buf,
                        tc.deltaT / n.limit);
        }
}

// The adjustable step: the smallest limit, the acoustic one scaled by maxCo
// instead of its default coefficient.
double adjustedDeltaT(const TimeControl& tc, const SolverSettings& s, const SignalSpeeds& v)
{
    const auto l = stepLimits(s, v);
    const double acoustic = l.acoustic / TimeStepLimitsT<double>::acousticCoefficient * tc.maxCo;
    double dt = std::min({acoustic, l.viscous, l.bodyForce, tc.maxDeltaT});
    if (!std::isfinite(dt)) dt = tc.deltaT;
    return dt;
}

// localSoundSpeed: the water's sound speed of the acoustic limit, printed
// last when courantSoundSpeed is local (0: not printed)
void printProgress(double t, long step, double dt, double maxSpeed, double wallPerStep, std::size_t particles,
                   double remaining, double localSoundSpeed)
{
    const double rate = wallPerStep > 0 ? double(particles) / wallPerStep : 0;
    std::printf("Time = %-12.6g step = %-8ld deltaT = %-10.4g |v|max = %-10.4g wall/step = %8.3f ms  "
                "particle-steps/s = %9.3e  ETA = %.0f s",
                t, step, dt, maxSpeed, 1e3 * wallPerStep, rate, std::max(remaining, 0.0));
    if (localSoundSpeed > 0) std::printf("  c = %.4g m/s", localSoundSpeed);
    std::printf("\n");
    std::fflush(stdout);
}

void runBenchmark(ParticleEngine& engine, double dt, long steps)
{
    const std::size_t n = engine.particleCount();
    for (int k = 0; k < 2; ++k) engine.step(dt);  // warm-up (allocations, first sort)
    engine.maxSpeed();
    const auto t0 = Clock::now();
    for (long k = 0; k < steps; ++k) engine.step(dt);
    engine.maxSpeed();  // forces completion of the device work
    const double wall = secondsSince(t0);
    engine.enableTimings(true);
    for (long k = 0; k < std::min<long>(steps, 20); ++k) engine.step(dt);
    if (const auto f = engine.fault())
        throw FatalError("Unstable solution", faultText(*f) + " during the benchmark steps");
    const StageTimings& st = engine.timings();
    double total = 0;
    for (double s : st.seconds) total += s;
    std::printf("\nBenchmark (%s)\n", engine.description().c_str());
    std::printf("  particles               %zu\n", n);
    std::printf("  steps                   %ld\n", steps);
    std::printf("  wall time               %.4f s\n", wall);
    std::printf("  time per step           %.4f ms\n", 1e3 * wall / steps);
    std::printf("  particle-steps/s        %.4e\n", double(n) * steps / wall);
    std::printf("  device memory           %zu bytes (%.1f bytes/particle)\n", engine.deviceBytes(),
                double(engine.deviceBytes()) / double(std::max<std::size_t>(n, 1)));
    std::printf("  stage shares (synchronised, %ld steps):\n", std::min<long>(steps, 20));
    for (std::size_t k = 0; k < st.names.size(); ++k)
        std::printf("    %-20s %6.1f %%\n", st.names[k].c_str(), total > 0 ? 100 * st.seconds[k] / total : 0.0);
}
}

void runSolver(const SolverOptions& options)
{
    const StopSignals signals;  // from the start, so a signal during set-up also stops cleanly
    const std::string& caseDir = options.caseDir;
    if (!std::filesystem::is_directory(caseDir))
        throw FatalError("Missing case directory", "case directory '" + caseDir + "' does not exist (see -case)",
                         SourceLocation{caseDir});
    const TimeControl tc = TimeControl::read(caseDir);
    const SolverSettings settings = readSolverSettings(caseDir);
    const auto [startTime, startName] = startingTime(tc, caseDir);

    StateMetadata meta;
    const ParticleFields initial = readState(stateFilePath(caseDir, startName), &meta,
                                             {fieldName::position, fieldName::velocity, fieldName::density,
                                              fieldName::pressure, fieldName::mass, fieldName::kind,
                                              fieldName::tag});
    std::printf("Reading time %s: %zu particles\n", startName.c_str(), initial.count());
    auto engine = makeEngine(options.device, settings, initial);
    if (const auto f = engine->fault())
        throw FatalError("Unhealthy initial state", faultText(*f) + " in " + stateFilePath(caseDir, startName));
    if (options.benchmarkSteps == 0) completeStartState(*engine, initial, meta, stateFilePath(caseDir, startName));
    std::printf("Backend : %s (%s)\n", engine->backend().c_str(), engine->description().c_str());
    std::printf("Device memory: %.1f MiB (%.1f bytes/particle)\n\n", engine->deviceBytes() / 1048576.0,
                double(engine->deviceBytes()) / double(std::max<std::size_t>(initial.count(), 1)));
    if (settings.periodic)
        std::printf("Periodic along %s: the water wraps into the domain's extent there\n\n",
                    periodicAxesText(settings.periodic).c_str());

    const SignalSpeeds startSpeeds = signalSpeeds(tc, settings, *engine);
    double dt = tc.adjustTimeStep ? std::min(tc.deltaT, adjustedDeltaT(tc, settings, startSpeeds)) : tc.deltaT;
    if (!tc.adjustTimeStep) checkFixedDeltaT(tc, settings, startSpeeds);
    {
        const auto l = stepLimits(settings, startSpeeds);
        std::printf("Time step limits: acoustic %.4g s, viscous %.4g s, body force %.4g s; deltaT %g%s\n",
                    l.acoustic, l.viscous, l.bodyForce, dt, tc.adjustTimeStep ? " (adjustable)" : " (fixed)");
        if (settings.hasWater() && tc.courantSoundSpeed == CourantSoundSpeed::local)
            std::printf("Acoustic limit with the local sound speed: the largest c(rho) of the water, at least c0 = "
                        "%g m/s (now %.4g m/s)\n",
                        settings.fluid().c0, startSpeeds.fluidSoundSpeed);
        if (settings.solid.subCycling)
            std::printf("Solid sub-cycling: %d solid steps in each half of this step, at most %d (the solid's "
                        "own limit, C h / (c_L + |v|max) with C = %g)\n",
                        solidSubSteps(tc, settings, dt, engine->maxSpeed()), settings.solid.maxSubSteps,
                        acousticCourant(tc));
        if (settings.solid.wallContact)
            std::printf("Solid-wall contact: noPenetration (a solid particle within dp of a wall particle does not "
                        "move into the wall)\n");
        std::printf("\n");
    }
    if (options.benchmarkSteps > 0)
    {
        engine->setSolidSubSteps(solidSubSteps(tc, settings, dt, engine->maxSpeed()));
        runBenchmark(*engine, dt, options.benchmarkSteps);
        return;
    }

    // the time and step index of the state read: a restart continues them exactly
    double t = meta.time;
    long index = meta.timeIndex;
    const long startIndex = index;
    const TimeAnchor anchor = readAnchor(meta, tc.deltaT);
    const TimeAnchor* fixedStep = tc.adjustTimeStep ? nullptr : &anchor;
    WriteSchedule schedule(tc, t, dt);
    WrittenTimes written(caseDir, tc.purgeWrite);
    const std::map<std::string, std::string> caseAttrs = caseAttributes(meta);
    SolverFunctions functions(caseDir);
    if (!functions.empty())
    {
        functions.start(currentState(*engine, functions, caseDir, t, startName, caseAttrs), startName);
        for (const std::string& f : functions.dataFiles()) std::printf("Function output: %s\n", f.c_str());
    }
    // a fixed step runs while endTime is more than half a step ahead (OpenFOAM);
    // an adjustable one lands on endTime
    const auto running = [&] { return tc.endTime - t > (tc.adjustTimeStep ? 1e-9 * dt : 0.5 * dt); };
    const auto wall0 = Clock::now();
    auto lastPrint = wall0;
    long stepsSincePrint = 0;
    bool writtenNow = true;
    GoodState good{startName, index};
    RemovedParticles removedSincePrint;
    std::size_t removedTotal = 0;
    std::printf("Starting time loop at t = %g (step %ld), endTime = %g, deltaT = %g\n\n", t, index, tc.endTime, dt);
    std::fflush(stdout);
    while (!stopSignal && running())
    {
        if (tc.adjustTimeStep)
        {
            dt = schedule.adjust(t, adjustedDeltaT(tc, settings, signalSpeeds(tc, settings, *engine)));
            dt = std::min(dt, tc.endTime - t);
        }
        engine->setTime(t);
        engine->setSolidSubSteps(solidSubSteps(tc, settings, dt, engine->maxSpeed()));
        engine->step(dt);
        ++index;
        t = fixedStep ? anchor.time + double(index - anchor.index) * dt : t + dt;
        ++stepsSincePrint;
        const RemovedParticles removed = engine->takeRemoved();
        removedSincePrint += removed;
        removedTotal += removed.total();
        if (const auto f = engine->fault())
        {
            if (removedSincePrint.total()) printRemoved(removedSincePrint, removedTotal);
            stopUnhealthy(*f, index, t, caseDir, good);
        }
        writtenNow = false;
        if (!functions.empty() && functions.due(index))
            functions.sample(currentState(*engine, functions, caseDir, t, timeName(t, tc.timePrecision), caseAttrs), index);
        if (schedule.due(t, index, dt))
        {
            good = {writeTime(*engine, caseDir, tc, t, index, dt, fixedStep, written, caseAttrs), index};
            writtenNow = true;
            functions.write();
        }
        const double sincePrint = secondsSince(lastPrint);
        if (index == startIndex + 1 || sincePrint >= progressInterval || !running() || stopSignal)
        {
            const double perStep = sincePrint / double(stepsSincePrint);
            const double stepsLeft = (tc.endTime - t) / dt;
            const SignalSpeeds v = signalSpeeds(tc, settings, *engine);
            printProgress(t, index, dt, v.maxSpeed, perStep, engine->particleCount(), stepsLeft * perStep,
                          tc.courantSoundSpeed == CourantSoundSpeed::local ? v.fluidSoundSpeed : 0.0);
            if (removedSincePrint.total()) printRemoved(removedSincePrint, removedTotal);
            removedSincePrint = RemovedParticles{};
            lastPrint = Clock::now();
            stepsSincePrint = 0;
        }
    }
    if (stopSignal)
        std::printf("\n%s received at t = %g (step %ld): %s\n", signalName(int(stopSignal)), t, index,
                    writtenNow ? "the current state is on disk, stopping" : "writing the current state and stopping");
    // the last state is always written (also when endTime is not a write time)
    if (!writtenNow) writeTime(*engine, caseDir, tc, t, index, dt, fixedStep, written, caseAttrs);
    if (!functions.empty())
    {
        functions.sample(currentState(*engine, functions, caseDir, t, timeName(t, tc.timePrecision), caseAttrs), index, true);
        functions.write();
    }
    const double wall = secondsSince(wall0);
    const long steps = index - startIndex;
    if (steps > 0)
    {
        std::printf("\n%ld steps in %.3f s: %.3e particle-steps/s\n", steps, wall,
                    double(engine->particleCount()) * steps / wall);
        printEnergyAuditMargins(engine->energyAuditMargins());
    }
}
}
