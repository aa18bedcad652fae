// system/controlDict: start, end, time step and write control (OpenFOAM keywords).
#pragma once
#include "dictionary/dictionary.H"
#include <string>

namespace sph
{
enum class StartFrom { startTime, firstTime, latestTime };
enum class WriteControl { timeStep, runTime, adjustableRunTime };
// the fluid's sound speed in the acoustic limit (timeStepLimits.H):
//   reference  c0, the paper's and Adami et al.'s choice
//   local      the largest local Tait sound speed c(rho) = c0 (rho/rho0)^3 of
//              the fluid particles (taitEos.H), at least c0: a compressed
//              splash particle then gets the step its own waves need
enum class CourantSoundSpeed { reference, local };

struct TimeControl
{
    StartFrom startFrom = StartFrom::latestTime;
    double startTime = 0;
    double endTime = 0;
    double deltaT = 0;          // fixed step, or the first step when adjustTimeStep
    SourceLocation deltaTWhere; // where deltaT was set (for the stability check's message)
    bool adjustTimeStep = false;
    // a fixed deltaT above a predicted stability limit runs (with a warning)
    // instead of being refused: for measuring where a scheme really breaks
    bool allowDeltaTAboveLimit = false;
    double maxCo = 0.25;        // acoustic Courant number when adjustTimeStep
    CourantSoundSpeed courantSoundSpeed = CourantSoundSpeed::reference;
    double maxDeltaT = 1e300;
    WriteControl writeControl = WriteControl::runTime;
    double writeInterval = 0;   // steps (timeStep) or seconds (runTime)
    int purgeWrite = 0;         // keep only the newest N written times (0: all)
    int timePrecision = 6;      // significant digits of time folder names

    // Reads <case>/system/controlDict; errors name file, line and keyword.
    static TimeControl read(const std::string& caseDir);
};

// Decides when to write, as OpenFOAM's Time does:
//   timeStep   after every step whose (absolute) time index is a multiple of
//              writeInterval
//   runTime    after the step that crosses startTime + k writeInterval, counting
//              a time within half a step before it as reached, so round-off in
//              the accumulated time neither skips nor doubles a write
//   adjustableRunTime  the same, and adjust() shortens an adjustable step so
//              that steps land on the write times
// Unlike OpenFOAM the write times count from controlDict's startTime, not from
// the time a run restarts at, so a run stopped by a signal and restarted
// writes the same times as an uninterrupted one (and restarts bit-identically).
class WriteSchedule
{
public:
    // startTime: where this run starts (a write time or not); firstDeltaT: its first step
    WriteSchedule(const TimeControl& tc, double startTime, double firstDeltaT);
    // after the step timeIndex of size deltaT that ended at time t
    bool due(double t, long timeIndex, double deltaT);
    // adjustableRunTime: the step from t no larger than deltaT after which a
    // whole number of equal steps reaches the next write time; deltaT otherwise
    double adjust(double t, double deltaT) const;

private:
    long writeIndex(double t, double deltaT) const;  // runTime: intervals reached at t
    const TimeControl& tc_;
    long lastWriteIndex_ = 0;
};
}
