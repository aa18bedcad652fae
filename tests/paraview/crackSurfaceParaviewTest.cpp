// crackSample's crack surface as ParaView reads it: a lattice block cut at
// x = 2.5 dp in two states (half the cut, then all of it) is run through
// runCrackSample, and checkCrackSurface.py (pvpython) opens the .pvd series
// and a .vtp and checks cells, points, arrays, bounds and the area ParaView
// integrates.
#include "crackLattice.H"
#include "sampling/crackSample.H"
#include <gtest/gtest.h>
#include <cstdlib>
#include <sstream>
#include <string>

using namespace sph;
using namespace sph::test;

namespace
{
class CrackSurfaceInParaView : public ::testing::Test
{
protected:
    static void SetUpTestSuite()
    {
        dir_ = new ScratchDirectory("paraviewCrackSurface");
        const CrackLattice l = crackLattice(6, 4, 3);
        auto cut = [](const CrackLattice& l, std::size_t s, std::size_t t) {
            return (l.cell(s)[0] < 3) != (l.cell(t)[0] < 3);
        };
        auto half = [&](const CrackLattice& l, std::size_t s, std::size_t t) {
            return cut(l, s, t) && l.cell(s)[1] < 2 && l.cell(t)[1] < 2;
        };
        auto opening = [&](std::size_t s) { return std::array<double, 3>{l.cell(s)[0] < 3 ? -0.002 : 0.002, 0, 0}; };
        writeTime(*dir_, 0.1, crackState(l, half), syntheticMetadata(0.1));
        writeTime(*dir_, 0.2, crackState(l, cut, opening), syntheticMetadata(0.2));
        writeFile(*dir_, "system/crackSampleDict", "damageThreshold 0;\n");
        CrackSampleOptions o;
        o.caseDir = dir_->str();
        std::ostringstream log;
        report_ = new CrackSampleReport(runCrackSample(o, log));
    }
    static void TearDownTestSuite()
    {
        delete report_;
        delete dir_;
    }

    // exit status of checkCrackSurface.py on file
    static int check(const std::string& file, const std::string& options)
    {
        const std::string pvpython = SPH_PVPYTHON;
        if (pvpython.empty() || pvpython.find("NOTFOUND") != std::string::npos)
        {
            ADD_FAILURE() << "pvpython was not found when configuring: install paraview and python3-paraview, "
                             "then re-run cmake";
            return -1;
        }
        const std::string command = "'" + pvpython + "' '" SPH_CHECK_CRACK_SURFACE_PY "' '" + file + "' " + options;
        const int status = std::system(command.c_str());
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }

    static ScratchDirectory* dir_;
    static CrackSampleReport* report_;
};

ScratchDirectory* CrackSurfaceInParaView::dir_ = nullptr;
CrackSampleReport* CrackSurfaceInParaView::report_ = nullptr;

const std::string cellArrays = "--expect-cell-arrays firstBrokenTime,springLength,body,normal ";
}

TEST_F(CrackSurfaceInParaView, theSeriesPlaysBothStatesWithTheCutsArea)
{
    ASSERT_FALSE(report_->surfaceSeriesFile.empty());
    // the whole cut: 4 x 3 facets of 0.01 m on x = 0.025
    EXPECT_EQ(check(report_->surfaceSeriesFile,
                    "--time latest --expect-times 2 --expect-cells 12 --expect-points 48 --expect-area 0.0012 " +
                        cellArrays + "--expect-point-arrays displacement "
                                     "--expect-bounds 0.025,0.025,-0.005,0.035,-0.005,0.025"),
              0);
    // half of it (rows y < 2 dp), no displacement field
    EXPECT_EQ(check(report_->surfaceSeriesFile,
                    "--time first --expect-times 2 --expect-cells 6 --expect-points 24 --expect-area 0.0006 " +
                        cellArrays + "--expect-bounds 0.025,0.025,-0.005,0.015,-0.005,0.025"),
              0);
}

TEST_F(CrackSurfaceInParaView, aSingleFileOpensAndMismatchesFail)
{
    ASSERT_EQ(report_->rows.size(), 2u);
    const std::string vtp = report_->rows[1].surfaceFile;
    EXPECT_EQ(check(vtp, "--expect-cells 12 --expect-area 0.0012"), 0);
    EXPECT_NE(check(vtp, "--expect-cells 13"), 0);
    EXPECT_NE(check(vtp, "--expect-area 0.0013"), 0);
    EXPECT_NE(check(vtp, "--expect-cell-arrays damage"), 0);
}
