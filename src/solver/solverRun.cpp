#include "solverRun.H"
#include "caseIO/stateFile.H"
#include "caseIO/timeDirectories.H"
#include "caseIO/xdmfSeries.H"
#include "fluid/timeStepLimits.H"
#include "particleEngine.H"
#include "solverSettings.H"
#include "timeControl.H"
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <algorithm>
#include <cmath>
#include <limits>

namespace sph
{
namespace
{
std::atomic<int> stopSignal{0};
extern "C" void onStopSignal(int sig) { stopSignal = sig; }

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string caseName(const std::string& caseDir)
{
    return std::filesystem::absolute(caseDir).lexically_normal().filename().string();
}

std::string xdmfName(const std::string& caseDir)
{
    std::string n = caseName(caseDir);
    if (n.empty() || n == ".") n = "case";
    return n + ".xdmf";
}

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

void writeTime(ParticleEngine& engine, const std::string& caseDir, const TimeControl& tc, double t, long index,
               double dt, const std::string& startName)
{
    ParticleFields host;
    engine.download(host);
    StateMetadata meta;
    meta.time = t;
    meta.timeIndex = index;
    meta.deltaT = dt;
    meta.attributes["precision"] = sizeof(real) == 4 ? "single" : "double";
    meta.attributes["backend"] = engine.backend();
    meta.attributes["application"] = "sphFsiFoam";
    const std::string name = timeName(t, tc.timePrecision);
    std::filesystem::create_directories(caseDir + "/" + name);
    writeState(stateFilePath(caseDir, name), host, meta);
    purgeOldTimes(caseDir, tc.purgeWrite, startName);
    writeXdmfSeries(caseDir, xdmfName(caseDir));
    std::printf("    writing time %s (%zu particles)\n", name.c_str(), host.count());
}

// Stability limits of the scene at the current largest speed (fluidRates.H
// physics); +infinity where a phase or cause is absent.
TimeStepLimitsT<double> stepLimits(const SolverSettings& s, double maxSpeed)
{
    const double inf = std::numeric_limits<double>::infinity();
    if (s.fluidModel != FluidModel::weaklyCompressible || s.fluidMaterial < 0) return {inf, inf, inf};
    const Material& w = s.fluid();
    return TimeStepLimitsT<double>::compute(s.h(), w.c0, maxSpeed, s.viscous ? w.mu : 0.0, w.rho0,
                                            norm(s.gravity));
}

// A fixed deltaT above a limit is refused before the first step.
void checkFixedDeltaT(const TimeControl& tc, const SolverSettings& s, double maxSpeed)
{
    const auto l = stepLimits(s, maxSpeed);
    using L = TimeStepLimitsT<double>;
    struct Named { const char* name; double limit, coefficient; const char* formula; };
    const Named all[3] = {
        {"acoustic", l.acoustic, L::acousticCoefficient, "C h / (c0 + |v|max)"},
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
            throw FatalError("Unstable time step", buf, tc.deltaTWhere);
        }
}

// The adjustable step: the smallest limit, the acoustic one scaled by maxCo
// instead of its default coefficient.
double adjustedDeltaT(const TimeControl& tc, const SolverSettings& s, double maxSpeed)
{
    const auto l = stepLimits(s, maxSpeed);
    const double acoustic = l.acoustic / TimeStepLimitsT<double>::acousticCoefficient * tc.maxCo;
    double dt = std::min({acoustic, l.viscous, l.bodyForce, tc.maxDeltaT});
    if (!std::isfinite(dt)) dt = tc.deltaT;
    return dt;
}

void printProgress(double t, long step, double dt, double wallPerStep, std::size_t particles, double remaining)
{
    const double rate = wallPerStep > 0 ? double(particles) / wallPerStep : 0;
    std::printf("Time = %-12.6g step = %-8ld deltaT = %-10.4g wall/step = %8.3f ms  particle-steps/s = %9.3e"
                "  ETA = %.0f s\n", t, step, dt, 1e3 * wallPerStep, rate, remaining);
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
    const std::string& caseDir = options.caseDir;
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
    std::printf("Backend : %s (%s)\n", engine->backend().c_str(), engine->description().c_str());
    std::printf("Device memory: %.1f MiB (%.1f bytes/particle)\n\n", engine->deviceBytes() / 1048576.0,
                double(engine->deviceBytes()) / double(std::max<std::size_t>(initial.count(), 1)));

    double dt = tc.adjustTimeStep ? std::min(tc.deltaT, adjustedDeltaT(tc, settings, engine->maxSpeed())) : tc.deltaT;
    if (!tc.adjustTimeStep) checkFixedDeltaT(tc, settings, engine->maxSpeed());
    {
        const auto l = stepLimits(settings, engine->maxSpeed());
        std::printf("Time step limits: acoustic %.4g s, viscous %.4g s, body force %.4g s; deltaT %g%s\n\n",
                    l.acoustic, l.viscous, l.bodyForce, dt, tc.adjustTimeStep ? " (adjustable)" : " (fixed)");
    }
    if (options.benchmarkSteps > 0)
    {
        runBenchmark(*engine, dt, options.benchmarkSteps);
        return;
    }

    std::signal(SIGINT, onStopSignal);
    std::signal(SIGTERM, onStopSignal);

    double t = meta.time;
    long index = meta.timeIndex;
    WriteSchedule schedule(tc, t, index);
    const long startIndex = index;
    const auto wall0 = Clock::now();
    auto lastPrint = wall0;
    long stepsSincePrint = 0;
    bool writtenNow = true;
    std::printf("Starting time loop at t = %g (step %ld), endTime = %g, deltaT = %g\n\n", t, index, tc.endTime, dt);
    while (t < tc.endTime - 1e-9 * dt)
    {
        if (tc.adjustTimeStep)
        {
            dt = adjustedDeltaT(tc, settings, engine->maxSpeed());
            dt = std::min(dt, tc.endTime - t);  // land on endTime
        }
        engine->step(dt);
        t += dt;
        ++index;
        ++stepsSincePrint;
        writtenNow = false;
        if (schedule.due(t, index))
        {
            writeTime(*engine, caseDir, tc, t, index, dt, startName);
            writtenNow = true;
        }
        const double sincePrint = secondsSince(lastPrint);
        if (sincePrint >= 2.0 || t >= tc.endTime - 1e-9 * dt)
        {
            const double perStep = sincePrint / double(stepsSincePrint);
            const double stepsLeft = (tc.endTime - t) / dt;
            printProgress(t, index, dt, perStep, engine->particleCount(), stepsLeft * perStep);
            lastPrint = Clock::now();
            stepsSincePrint = 0;
        }
        if (stopSignal)
        {
            std::printf("\nSignal %d received at t = %g: writing the current state and stopping\n",
                        int(stopSignal), t);
            break;
        }
    }
    if (!writtenNow) writeTime(*engine, caseDir, tc, t, index, dt, startName);
    const double wall = secondsSince(wall0);
    const long steps = index - startIndex;
    if (steps > 0)
        std::printf("\n%ld steps in %.3f s: %.3e particle-steps/s\n", steps, wall,
                    double(engine->particleCount()) * steps / wall);
}
}
