// Writes a two-time synthetic case with sphCaseIO, indexes it with
// writeXdmfSeries and has ParaView (pvbatch + renderState.py) open, check and
// render it.
#include "caseIO/stateFile.H"
#include "caseIO/timeDirectories.H"
#include "caseIO/xdmfSeries.H"
#include "scratchDirectory.H"
#include "sphCore/hostDevice.H"
#include <gtest/gtest.h>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace sph;

namespace
{
// an 8 x 8 x 4 block of particles; at the later time the top layer has gone
// and the rest has moved
ParticleFields blockState(double t)
{
    const int nx = 8, ny = 8, nz = t == 0 ? 4 : 3;
    const std::size_t n = std::size_t(nx) * ny * nz;
    ParticleFields p(n);
    real* x = p.add<real>(fieldName::position, 3);
    real* v = p.add<real>(fieldName::velocity, 3);
    real* pressure = p.add<real>(fieldName::pressure);
    real* stress = p.add<real>("stress", 6);
    std::int8_t* kind = p.add<std::int8_t>(fieldName::kind);
    std::int64_t* id = p.add<std::int64_t>(fieldName::id);
    std::size_t i = 0;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int l = 0; l < nx; ++l, ++i)
            {
                x[i] = real(0.1 * l + t);
                x[n + i] = real(0.1 * j);
                x[2 * n + i] = real(0.1 * k);
                v[i] = real(std::sin(l + t));
                pressure[i] = real(1000 * (nz - k) + 10 * l);
                stress[3 * n + i] = real(j);
                kind[i] = std::int8_t(l == 0 ? 1 : 0);
                id[i] = std::int64_t(i) + (std::int64_t(1) << 40);
            }
    return p;
}

class RenderState : public ::testing::Test
{
protected:
    static void SetUpTestSuite()
    {
        dir_ = new test::ScratchDirectory("paraview");
        for (double t : {0.0, 0.05})
        {
            fs::create_directories(dir_->path() / timeName(t));
            StateMetadata meta;
            meta.time = t;
            writeState(stateFilePath(dir_->str(), timeName(t)), blockState(t), meta);
        }
        writeXdmfSeries(dir_->str(), "block.xdmf");
    }
    static void TearDownTestSuite()
    {
        delete dir_;
        dir_ = nullptr;
    }

    // exit status of renderState.py on the case, writing <name>.png
    static int render(const std::string& name, const std::string& options)
    {
        const std::string pvbatch = SPH_PVBATCH, xvfbRun = SPH_XVFB_RUN;
        if (pvbatch.empty() || pvbatch.find("NOTFOUND") != std::string::npos ||
            xvfbRun.empty() || xvfbRun.find("NOTFOUND") != std::string::npos)
        {
            ADD_FAILURE() << "pvbatch or xvfb-run was not found when configuring (pvbatch='" << pvbatch
                          << "', xvfb-run='" << xvfbRun << "'): install paraview, python3-paraview and "
                          << "xvfb, then re-run cmake";
            return -1;
        }
        // -n: start xvfb-run's search for a free display at a number of this
        // process, so that concurrent tests do not race for the same one;
        // -f: X authority file in the test's own folder, not a shared /tmp one;
        // -noreset: the X server must not reset when pvbatch closes its first
        // connection, else reconnecting during the reset fails under load
        const std::string display = std::to_string(100 + ::getpid() % 20000);
        const std::string command = "'" + xvfbRun + "' -a -n " + display + " -f '" + (*dir_ / (name + ".xauth")) +
                                    "' -s '-screen 0 1280x1024x24 -noreset' '" + pvbatch + "' '" SPH_RENDER_STATE_PY
                                    "' '" + (*dir_ / "block.xdmf") + "' '" + png(name) + "' " + options;
        const int status = std::system(command.c_str());
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    static std::string png(const std::string& name) { return *dir_ / (name + ".png"); }

    static test::ScratchDirectory* dir_;
};

test::ScratchDirectory* RenderState::dir_ = nullptr;

const std::uintmax_t blankImageBytes = 15000;  // an empty 1024x768 view is ~6 KB
}

TEST_F(RenderState, latestTimeHasAllArraysAndRenders)
{
    ASSERT_EQ(render("latest", "--array pressure --expect-points 192 --expect-times 2 --time latest "
                               "--expect-arrays position,velocity,pressure,stress,kind,id"),
              0);
    ASSERT_TRUE(fs::is_regular_file(png("latest")));
    EXPECT_GT(fs::file_size(png("latest")), blankImageBytes);
}

TEST_F(RenderState, firstTimeHasItsOwnParticlesAndRendersAVector)
{
    ASSERT_EQ(render("first", "--array velocity --expect-points 256 --expect-times 2 --time first"), 0);
    ASSERT_TRUE(fs::is_regular_file(png("first")));
    EXPECT_GT(fs::file_size(png("first")), blankImageBytes);
}

TEST_F(RenderState, mismatchedExpectationsFail)
{
    EXPECT_NE(render("badPoints", "--expect-points 256 --time latest"), 0);
    EXPECT_NE(render("badArray", "--expect-arrays pressure,vorticity"), 0);
    EXPECT_NE(render("badTimes", "--expect-times 3"), 0);
    EXPECT_FALSE(fs::exists(png("badPoints")));
}
