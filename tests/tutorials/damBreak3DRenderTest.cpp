// damBreak3D's initial state: blockParticles on a copy of the tutorial, then
// ParaView (pvbatch + renderState.py, off-screen under xvfb-run) opens the
// case's XDMF index, finds the particles blockParticles reported and the core
// arrays, and renders damBreak3D_initial.png into the build directory.
#include "appTestSupport.H"
#include "caseIO/stateFile.H"
#include "caseIO/timeDirectories.H"
#include <gtest/gtest.h>
#include <filesystem>
#include <regex>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace sph;
using namespace sph::test;

TEST(DamBreak3D, initialStateOpensAndRendersInParaView)
{
    const std::string pvbatch = SPH_PVBATCH, xvfbRun = SPH_XVFB_RUN;
    ASSERT_FALSE(pvbatch.empty() || pvbatch.find("NOTFOUND") != std::string::npos ||
                 xvfbRun.empty() || xvfbRun.find("NOTFOUND") != std::string::npos)
        << "pvbatch or xvfb-run was not found when configuring (pvbatch='" << pvbatch << "', xvfb-run='" << xvfbRun
        << "'): install paraview, python3-paraview and xvfb, then re-run cmake";

    CaseCopy c(fs::path(SPH_TUTORIALS_DIR) / "damBreak3D", "damBreak3D", CaseCopy::Copy::inputsOnly);
    const AppResult r = c.blockParticles();
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m, std::regex("\n    total +([0-9]+)\n"))) << r.out;
    const std::size_t reported = std::stoul(m[1]);
    EXPECT_EQ(readStateInfo(stateFilePath(c.str(), "0")).count, reported);
    ASSERT_TRUE(fs::is_regular_file(c / "damBreak3D.xdmf"));

    const fs::path png = fs::path(SPH_TUTORIAL_PNG_DIR) / "damBreak3D_initial.png";
    fs::remove(png);
    // as tests/paraview: a display number of this process, the X authority
    // file in the test's folder, and -noreset so pvbatch can reconnect
    const std::string display = std::to_string(100 + ::getpid() % 20000);
    const std::string command = "'" + xvfbRun + "' -a -n " + display + " -f '" + (c / "xauth").string() +
                                "' -s '-screen 0 1280x1024x24 -noreset' '" + pvbatch + "' '" SPH_RENDER_STATE_PY "' '" +
                                (c / "damBreak3D.xdmf").string() + "' '" + png.string() + "' --array pressure" +
                                " --expect-points " + std::to_string(reported) + " --expect-times 1 --time first" +
                                " --expect-arrays position,velocity,pressure,density,kind";
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command;
    ASSERT_TRUE(fs::is_regular_file(png));
    EXPECT_GT(fs::file_size(png), 15000u) << "an empty view is ~6 KB";
}
