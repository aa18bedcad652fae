// readSolverSettings: the solid scheme's momentum form of system/sphSchemes.
#include "../caseIO/scratchDirectory.H"
#include "solver/solverSettings.H"
#include "sphCore/fatalError.H"
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>

using namespace sph;
using namespace sph::test;

namespace
{
void write(const std::string& path, const std::string& text)
{
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    std::ofstream(path) << text;
}

// a minimal case: one solid material, the given sphSchemes text
void writeCase(const ScratchDirectory& dir, const std::string& schemes)
{
    write(dir / "system/blockParticlesDict", "dp 0.01; domain { min (0 0 0); max (1 1 1); }\n");
    write(dir / "constant/physicalProperties",
          "gravity (0 0 0); materials { steel { type solid; rho 1000; E 1e6; nu 0.3; } }\n");
    write(dir / "system/sphSchemes", schemes);
}
}

TEST(SolverSettings, solidMomentumFormIsThePapersByDefaultAndSelectable)
{
    ScratchDirectory dir("settingsMomentum");
    writeCase(dir, "hOverDp 1.3;\n");
    EXPECT_EQ(readSolverSettings(dir.str()).solid.momentum, SolidMomentumForm::paper);
    writeCase(dir, "solid { type pseudoSpring; momentum { type conservative; } }\n");
    EXPECT_EQ(readSolverSettings(dir.str()).solid.momentum, SolidMomentumForm::conservative);
    writeCase(dir, "solid { type pseudoSpring; momentum { type conserving; } }\n");
    try
    {
        readSolverSettings(dir.str());
        FAIL() << "an unknown momentum form must be an error";
    }
    catch (const FatalError& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("conservative"), std::string::npos) << what;  // the valid choices are listed
        EXPECT_NE(what.find("paper"), std::string::npos) << what;
        EXPECT_NE(what.find("sphSchemes"), std::string::npos) << what;    // and the file
    }
}
