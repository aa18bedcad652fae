// system/controlDict: start, end, time step and write control (OpenFOAM keywords).
#pragma once
#include "dictionary/dictionary.H"
#include <string>

namespace sph
{
enum class StartFrom { startTime, firstTime, latestTime };
enum class WriteControl { timeStep, runTime, adjustableRunTime };

struct TimeControl
{
    StartFrom startFrom = StartFrom::latestTime;
    double startTime = 0;
    double endTime = 0;
    double deltaT = 0;          // fixed step, or the first step when adjustTimeStep
    SourceLocation deltaTWhere; // where deltaT was set (for the stability check's message)
    bool adjustTimeStep = false;
    double maxCo = 0.25;        // acoustic Courant number when adjustTimeStep
    double maxDeltaT = 1e300;
    WriteControl writeControl = WriteControl::runTime;
    double writeInterval = 0;   // steps (timeStep) or seconds (runTime)
    int purgeWrite = 0;         // keep only the newest N written times (0: all)
    int timePrecision = 6;      // significant digits of time folder names

    // Reads <case>/system/controlDict; errors name file, line and keyword.
    static TimeControl read(const std::string& caseDir);
};

// Decides when to write: after step 'timeIndex' ending at time t.
class WriteSchedule
{
public:
    WriteSchedule(const TimeControl& tc, double startTime, long startIndex);
    bool due(double t, long timeIndex);  // true once per write interval
private:
    const TimeControl& tc_;
    double nextTime_;
    long startIndex_;
};
}
