// SIGTERM / SIGINT stop sphFsiFoam cleanly: exit code 0, the state of the
// current time written (complete, no temporary left, in the ParaView index),
// and the log says which signal arrived.
#include "appTestSupport.H"
#include "caseIO/stateFile.H"
#include "caseIO/timeDirectories.H"
#include <gtest/gtest.h>
#include <chrono>
#include <csignal>
#include <thread>

using namespace sph;
using namespace sph::test;

namespace
{
void expectCleanStop(int sig, const std::string& signalName)
{
    CaseCopy c(testCase("freeFall"), "freeFall");
    // a run that would go on for hours, writing nothing on its own
    c.set("system/controlDict", "endTime", "1e6");
    c.set("system/controlDict", "writeInterval", "1e5");
    // no gravity: the particles stay in the domain (they would fall out and be removed)
    c.set("constant/physicalProperties", "gravity", "(0 0 0)");
    ASSERT_EQ(c.blockParticles().exitCode, 0);
    BackgroundApp run = c.startSphFsiFoam();
    ASSERT_TRUE(run.waitForOutput("Time = ", 20)) << "no progress line";
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    run.sendSignal(sig);
    const AppResult r = run.wait(20);
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_NE(r.out.find(signalName + " received at t = "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\nEnd\n"), std::string::npos) << r.out;

    const std::vector<std::string> times = c.times();
    ASSERT_EQ(times.size(), 2u) << r.out;
    EXPECT_EQ(times[0], "0");
    StateMetadata meta;
    const ParticleFields s = readState(stateFilePath(c.str(), times[1]), &meta);
    EXPECT_EQ(s.count(), 125u);
    EXPECT_GT(meta.time, 0.0);
    EXPECT_GT(meta.timeIndex, 0);
    EXPECT_EQ(timeName(meta.time), times[1]);
    EXPECT_NE(r.out.find("    writing time " + times[1] + " "), std::string::npos) << r.out;
    EXPECT_EQ(c.tempFiles(), std::vector<std::string>{});
    const std::string xdmf = readText(c / "freeFall.xdmf");
    EXPECT_NE(xdmf.find(times[1] + "/particles.h5:/fields/position"), std::string::npos) << xdmf;
}
}

TEST(StopSignal, sigtermWritesTheCurrentStateAndExitsWithZero) { expectCleanStop(SIGTERM, "SIGTERM"); }

TEST(StopSignal, sigintWritesTheCurrentStateAndExitsWithZero) { expectCleanStop(SIGINT, "SIGINT"); }
