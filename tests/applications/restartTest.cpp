// A run stopped at T/2 and restarted (startFrom latestTime) ends in the same
// bytes at T as an uninterrupted run, on the CPU backend: the time, the step
// index, the particle order (written cell-sorted, re-sorted stably) and every
// field must carry over exactly.
#include "appTestSupport.H"
#include "caseIO/stateFile.H"
#include "caseIO/timeDirectories.H"
#include "sphCore/hostDevice.H"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>

using namespace sph;
using namespace sph::test;

namespace
{
struct RestartCase
{
    const char* name;
    const char* endTime;   // T
    const char* halfTime;  // T/2 = writeInterval
    bool adjustable;       // adjustTimeStep yes, writeControl adjustableRunTime
};

void setUpRun(const CaseCopy& c, const RestartCase& rc, const char* endTime)
{
    c.set("system/controlDict", "endTime", endTime);
    c.set("system/controlDict", "writeInterval", rc.halfTime);
    if (rc.adjustable)
    {
        c.set("system/controlDict", "adjustTimeStep", "yes");
        c.set("system/controlDict", "maxCo", "0.4");
        c.set("system/controlDict", "writeControl", "adjustableRunTime");
    }
}

void expectRestartIsBitIdentical(const RestartCase& rc)
{
    CaseCopy a(testCase(rc.name), std::string(rc.name) + "A"), b(testCase(rc.name), std::string(rc.name) + "B");
    setUpRun(a, rc, rc.endTime);
    ASSERT_EQ(a.blockParticles().exitCode, 0);
    const AppResult runA = a.sphFsiFoam();
    ASSERT_EQ(runA.exitCode, 0) << runA.out << runA.err;
    ASSERT_EQ(a.times(), (std::vector<std::string>{"0", rc.halfTime, rc.endTime})) << runA.out;

    setUpRun(b, rc, rc.halfTime);
    ASSERT_EQ(b.blockParticles().exitCode, 0);
    const AppResult firstHalf = b.sphFsiFoam();
    ASSERT_EQ(firstHalf.exitCode, 0) << firstHalf.out << firstHalf.err;
    b.set("system/controlDict", "endTime", rc.endTime);
    const AppResult secondHalf = b.sphFsiFoam();
    ASSERT_EQ(secondHalf.exitCode, 0) << secondHalf.out << secondHalf.err;
    EXPECT_NE(secondHalf.out.find(std::string("Reading time ") + rc.halfTime + ":"), std::string::npos)
        << secondHalf.out;
    ASSERT_EQ(b.times(), a.times());

    for (const char* t : {rc.halfTime, rc.endTime})
    {
        SCOPED_TRACE(std::string("time ") + t);
        StateMetadata metaA, metaB;
        const ParticleFields sa = readState(stateFilePath(a.str(), t), &metaA);
        const ParticleFields sb = readState(stateFilePath(b.str(), t), &metaB);
        EXPECT_TRUE(sa.identical(sb));
        EXPECT_EQ(metaA.time, metaB.time);
        EXPECT_EQ(metaA.timeIndex, metaB.timeIndex);
        EXPECT_EQ(metaA.deltaT, metaB.deltaT);
        const RawState rawA = readRawState(stateFilePath(a.str(), t));
        EXPECT_GE(rawA.datasets.size(), 7u);
        EXPECT_TRUE(rawA == readRawState(stateFilePath(b.str(), t))) << "HDF5 datasets or attributes differ";
    }
    // the comparison is not of untouched states: the fluid moves
    const ParticleFields last = readState(stateFilePath(a.str(), rc.endTime));
    const real* v = last.get<real>(fieldName::velocity);
    double largest = 0;
    for (std::size_t i = 0; i < 3 * last.count(); ++i) largest = std::max(largest, double(std::abs(v[i])));
    EXPECT_GT(largest, 1e-4);
}
}

TEST(Restart, freeFallIsBitIdentical) { expectRestartIsBitIdentical({"freeFall", "0.1", "0.05", false}); }

TEST(Restart, weaklyCompressibleIsBitIdentical)
{
    expectRestartIsBitIdentical({"damBreakTiny", "0.004", "0.002", false});
}

TEST(Restart, weaklyCompressibleAdjustableStepIsBitIdentical)
{
    // the adjusted steps land on the write times 0.002 and 0.004
    expectRestartIsBitIdentical({"damBreakTiny", "0.004", "0.002", true});
}
