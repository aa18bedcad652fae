#include "timeControl.H"
#include <algorithm>
#include <cmath>

namespace sph
{
TimeControl TimeControl::read(const std::string& caseDir)
{
    const Dictionary d = Dictionary::readFile(caseDir + "/system/controlDict");
    d.checkKeywords({"application", "startFrom", "startTime", "stopAt", "endTime", "deltaT", "writeControl",
                     "writeInterval", "purgeWrite", "writeFormat", "writePrecision", "timePrecision",
                     "adjustTimeStep", "maxCo", "maxDeltaT", "functions", "runTimeModifiable",
                     "allowDeltaTAboveLimit", "courantSoundSpeed"});
    TimeControl tc;
    const std::string sf = d.getChoiceOr("startFrom", {"startTime", "firstTime", "latestTime"}, "latestTime");
    tc.startFrom = sf == "startTime" ? StartFrom::startTime
                 : sf == "firstTime" ? StartFrom::firstTime : StartFrom::latestTime;
    tc.startTime = d.getScalarOr("startTime", 0.0, &dimTime);
    d.getChoiceOr("stopAt", {"endTime"}, "endTime");
    tc.endTime = d.getScalar("endTime", &dimTime);
    if (tc.endTime < tc.startTime) d.fail("endTime", "endTime must not be before startTime");
    tc.deltaT = d.getPositive("deltaT", &dimTime);
    tc.deltaTWhere = d.entry("deltaT").where;
    tc.adjustTimeStep = d.getBoolOr("adjustTimeStep", false);
    tc.allowDeltaTAboveLimit = d.getBoolOr("allowDeltaTAboveLimit", false);
    tc.maxCo = d.getScalarOr("maxCo", tc.maxCo);
    if (!(tc.maxCo > 0 && tc.maxCo <= 1)) d.fail("maxCo", "maxCo must be in (0, 1]");
    tc.courantSoundSpeed = d.getChoiceOr("courantSoundSpeed", {"reference", "local"}, "reference") == "local"
                               ? CourantSoundSpeed::local : CourantSoundSpeed::reference;
    tc.maxDeltaT = d.getScalarOr("maxDeltaT", tc.maxDeltaT, &dimTime);
    const std::string wc = d.getChoiceOr("writeControl", {"timeStep", "runTime", "adjustableRunTime"}, "runTime");
    tc.writeControl = wc == "timeStep" ? WriteControl::timeStep
                    : wc == "runTime" ? WriteControl::runTime : WriteControl::adjustableRunTime;
    tc.writeInterval = d.getPositive("writeInterval");
    if (tc.writeControl == WriteControl::timeStep && tc.writeInterval != std::floor(tc.writeInterval))
        d.fail("writeInterval", "writeControl timeStep needs a whole number of steps");
    tc.purgeWrite = int(d.getIntOr("purgeWrite", 0));
    if (tc.purgeWrite < 0) d.fail("purgeWrite", "purgeWrite must be >= 0");
    tc.timePrecision = int(d.getIntOr("timePrecision", 6));
    if (tc.timePrecision < 1 || tc.timePrecision > 17) d.fail("timePrecision", "timePrecision must be 1..17");
    d.getChoiceOr("writeFormat", {"binary"}, "binary");
    return tc;
}

WriteSchedule::WriteSchedule(const TimeControl& tc, double startTime, double firstDeltaT)
    : tc_(tc), lastWriteIndex_(writeIndex(startTime, firstDeltaT))
{
}

long WriteSchedule::writeIndex(double t, double deltaT) const
{
    return long(std::floor((t - tc_.startTime + 0.5 * deltaT) / tc_.writeInterval));
}

bool WriteSchedule::due(double t, long timeIndex, double deltaT)
{
    if (tc_.writeControl == WriteControl::timeStep) return timeIndex % long(tc_.writeInterval) == 0;
    const long k = writeIndex(t, deltaT);
    if (k <= lastWriteIndex_) return false;
    lastWriteIndex_ = k;
    return true;
}

double WriteSchedule::adjust(double t, double deltaT) const
{
    if (tc_.writeControl != WriteControl::adjustableRunTime) return deltaT;
    const double toNextWrite = tc_.startTime + double(lastWriteIndex_ + 1) * tc_.writeInterval - t;
    if (!(toNextWrite > 0)) return deltaT;
    const double steps = std::ceil(toNextWrite / deltaT * (1 - 1e-12));
    return toNextWrite / std::max(steps, 1.0);
}
}
