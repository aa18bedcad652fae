// controlDict's write and start control, as in OpenFOAM: writeControl
// timeStep / runTime (the step within half a step of a write time writes),
// purgeWrite (of this run's writes), startFrom startTime / firstTime /
// latestTime; the last state of a run is always written; output is atomic
// (no *.tmp is left, a stale one is not a time).
#include "appTestSupport.H"
#include "caseIO/stateFile.H"
#include "caseIO/timeDirectories.H"
#include <gtest/gtest.h>
#include <filesystem>

namespace fs = std::filesystem;
using namespace sph;
using namespace sph::test;

namespace
{
using Names = std::vector<std::string>;

class WriteControl : public ::testing::Test
{
protected:
    CaseCopy c{testCase("freeFall"), "freeFall"};
    void SetUp() override { ASSERT_EQ(c.blockParticles().exitCode, 0); }
    AppResult run()
    {
        AppResult r = c.sphFsiFoam();
        EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
        EXPECT_EQ(c.tempFiles(), Names{});
        return r;
    }
    // the times the ParaView index lists, in order
    Names indexedTimes() const
    {
        const std::string xdmf = readText(c / "freeFall.xdmf");
        Names names;
        const std::string open = "<Grid Name=\"";
        for (std::size_t at = xdmf.find(open); at != std::string::npos; at = xdmf.find(open, at + 1))
        {
            const std::size_t from = at + open.size();
            const std::string name = xdmf.substr(from, xdmf.find('"', from) - from);
            if (name != "particles") names.push_back(name);
        }
        return names;
    }
};
}

TEST_F(WriteControl, runTimeWritesEveryInterval)
{
    c.set("system/controlDict", "writeInterval", "0.02");
    const AppResult r = run();
    EXPECT_EQ(c.times(), (Names{"0", "0.02", "0.04", "0.06", "0.08", "0.1"})) << r.out;
    EXPECT_EQ(indexedTimes(), c.times());
    StateMetadata meta;
    readState(stateFilePath(c.str(), "0.1"), &meta);
    EXPECT_EQ(meta.timeIndex, 100);
    EXPECT_EQ(meta.time, 0.1) << "the time of a fixed step is 100 x 0.001, not a drifting sum";
}

TEST_F(WriteControl, runTimeWritesTheStepWithinHalfAStepOfTheWriteTime)
{
    // steps of 0.003: 0.021 and 0.039 are the steps within half a step of 0.02
    // and 0.04; 0.06 is endTime (20 steps)
    c.set("system/controlDict", "deltaT", "0.003");
    c.set("system/controlDict", "writeInterval", "0.02");
    c.set("system/controlDict", "endTime", "0.06");
    const AppResult r = run();
    EXPECT_EQ(c.times(), (Names{"0", "0.021", "0.039", "0.06"})) << r.out;
}

TEST_F(WriteControl, fixedStepStopsWithinHalfAStepOfEndTime)
{
    c.set("system/controlDict", "endTime", "0.1004");
    const AppResult r = run();
    EXPECT_EQ(c.times(), (Names{"0", "0.05", "0.1"})) << r.out;
}

TEST_F(WriteControl, timeStepCountsTheAbsoluteStepIndexAndTheLastStateIsWritten)
{
    c.set("system/controlDict", "writeControl", "timeStep");
    c.set("system/controlDict", "writeInterval", "30");
    run();
    EXPECT_EQ(c.times(), (Names{"0", "0.03", "0.06", "0.09", "0.1"}));
    // a restart at step 100 writes steps 120, 150, 180 (not 130, 160, 190)
    c.set("system/controlDict", "endTime", "0.2");
    run();
    EXPECT_EQ(c.times(), (Names{"0", "0.03", "0.06", "0.09", "0.1", "0.12", "0.15", "0.18", "0.2"}));
    EXPECT_EQ(indexedTimes(), c.times());
    StateMetadata meta;
    readState(stateFilePath(c.str(), "0.2"), &meta);
    EXPECT_EQ(meta.timeIndex, 200);
    EXPECT_EQ(meta.time, 0.2) << "the restart continues 200 x 0.001";
}

TEST_F(WriteControl, purgeWriteKeepsTheNewestWritesOfThisRun)
{
    c.set("system/controlDict", "writeInterval", "0.02");
    c.set("system/controlDict", "purgeWrite", "2");
    run();
    EXPECT_EQ(c.times(), (Names{"0", "0.08", "0.1"}));
    EXPECT_EQ(indexedTimes(), c.times());
    // a restart purges only what it wrote itself
    c.set("system/controlDict", "endTime", "0.16");
    run();
    EXPECT_EQ(c.times(), (Names{"0", "0.08", "0.1", "0.14", "0.16"}));
    EXPECT_EQ(indexedTimes(), c.times());
}

TEST_F(WriteControl, startFromPicksTheTimeToRestartFrom)
{
    run();  // 0, 0.05, 0.1
    const ParticleFields at01 = readState(stateFilePath(c.str(), "0.1"));
    c.set("system/controlDict", "startFrom", "startTime");
    c.set("system/controlDict", "startTime", "0.05");
    AppResult r = run();
    EXPECT_NE(r.out.find("Reading time 0.05:"), std::string::npos) << r.out;
    EXPECT_TRUE(readState(stateFilePath(c.str(), "0.1")).identical(at01));

    c.set("system/controlDict", "startTime", "0.07");
    r = c.sphFsiFoam();
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("no time folder 0.07"), std::string::npos) << r.err;

    c.set("system/controlDict", "startFrom", "firstTime");
    c.set("system/controlDict", "startTime", "0");
    r = run();
    EXPECT_NE(r.out.find("Reading time 0:"), std::string::npos) << r.out;
    EXPECT_TRUE(readState(stateFilePath(c.str(), "0.1")).identical(at01));

    c.set("system/controlDict", "startFrom", "latestTime");
    r = run();
    EXPECT_NE(r.out.find("Reading time 0.1:"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("writing time"), std::string::npos) << "nothing to do at endTime:\n" << r.out;
    EXPECT_EQ(c.times(), (Names{"0", "0.05", "0.1"}));
}

TEST_F(WriteControl, staleTemporaryIsNotATime)
{
    // what a run killed while writing time 0.5 leaves behind
    fs::create_directories(c / "0.5");
    writeText(c / "0.5/particles.h5.tmp", "partial");
    const AppResult r = c.sphFsiFoam();
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("Reading time 0:"), std::string::npos) << r.out;
    EXPECT_EQ(c.times(), (Names{"0", "0.05", "0.1"}));
    EXPECT_EQ(indexedTimes(), c.times());
    EXPECT_EQ(c.tempFiles(), Names{"0.5/particles.h5.tmp"});  // not the solver's to remove
}
