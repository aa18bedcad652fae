// readSolverSettings: the solid scheme's momentum form, spring strain, sub-cycling and wall contact of
// system/sphSchemes.
#include "../caseIO/scratchDirectory.H"
#include "solver/solverSettings.H"
#include "sphCore/fatalError.H"
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <initializer_list>

using namespace sph;
using namespace sph::test;

namespace
{
void write(const std::string& path, const std::string& text)
{
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    std::ofstream(path) << text;
}

// a minimal case: one solid material (and water with withWater), the given sphSchemes text
void writeCase(const ScratchDirectory& dir, const std::string& schemes, bool withWater = false)
{
    write(dir / "system/blockParticlesDict", "dp 0.01; domain { min (0 0 0); max (1 1 1); }\n");
    write(dir / "constant/physicalProperties",
          std::string("gravity (0 0 0); materials { steel { type solid; rho 1000; E 1e6; nu 0.3; } ") +
              (withWater ? "water { type fluid; rho 1000; c0 20; } " : "") + "}\n");
    write(dir / "system/sphSchemes", schemes);
}

// the message of the FatalError readSolverSettings throws for the case (empty: none)
std::string errorOf(const ScratchDirectory& dir)
{
    try
    {
        readSolverSettings(dir.str());
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "";
}

// the case's sphSchemes names an unknown type: the error names the file and lists the valid choices
void expectUnknownTypeListsChoices(const ScratchDirectory& dir, const std::string& schemes,
                                   std::initializer_list<const char*> choices)
{
    writeCase(dir, schemes);
    const std::string what = errorOf(dir);
    for (const char* c : choices) EXPECT_NE(what.find(c), std::string::npos) << what;
    EXPECT_NE(what.find("sphSchemes"), std::string::npos) << what;
}
}

TEST(SolverSettings, solidSubCyclingIsOffByDefaultAndNeedsWater)
{
    ScratchDirectory dir("settingsSubCycling");
    writeCase(dir, "hOverDp 1.3;\n", true);
    EXPECT_FALSE(readSolverSettings(dir.str()).solid.subCycling);
    writeCase(dir, "solid { type pseudoSpring; subCycling { type heldFluidForce; maxSubSteps 8; } }\n", true);
    const SolverSettings s = readSolverSettings(dir.str());
    EXPECT_TRUE(s.solid.subCycling);
    EXPECT_EQ(s.solid.maxSubSteps, 8);
    // an unknown type lists the valid ones
    writeCase(dir, "solid { type pseudoSpring; subCycling { type held; } }\n", true);
    std::string what = errorOf(dir);
    EXPECT_NE(what.find("heldFluidForce"), std::string::npos) << what;
    EXPECT_NE(what.find("none"), std::string::npos) << what;
    writeCase(dir, "solid { type pseudoSpring; subCycling { type heldFluidForce; maxSubSteps 0; } }\n", true);
    what = errorOf(dir);
    EXPECT_NE(what.find("maxSubSteps"), std::string::npos) << what;
    EXPECT_NE(what.find("sphSchemes"), std::string::npos) << what;
    // without water there is nothing to sub-cycle inside
    writeCase(dir, "solid { type pseudoSpring; subCycling { type heldFluidForce; } }\n", false);
    what = errorOf(dir);
    EXPECT_NE(what.find("needs a fluid material"), std::string::npos) << what;
}

// the momentum form (paper: eq. (22) as printed) and the spring strain
// (elongation) by default, each selectable, an unknown one an error
TEST(SolverSettings, solidMomentumFormAndSpringStrainHaveDefaultsAndAreSelectable)
{
    ScratchDirectory dir("settingsSolidChoices");
    writeCase(dir, "hOverDp 1.3;\n");
    const SolidScheme defaults = readSolverSettings(dir.str()).solid;
    EXPECT_EQ(defaults.momentum, SolidMomentumForm::paper);
    EXPECT_EQ(defaults.springStrain, SpringStrainMeasure::elongation);
    writeCase(dir, "solid { type pseudoSpring; momentum { type conservative; } springStrain { type particleStrain; } }\n");
    const SolidScheme chosen = readSolverSettings(dir.str()).solid;
    EXPECT_EQ(chosen.momentum, SolidMomentumForm::conservative);
    EXPECT_EQ(chosen.springStrain, SpringStrainMeasure::particleStrain);
    expectUnknownTypeListsChoices(dir, "solid { type pseudoSpring; momentum { type conserving; } }\n",
                                  {"conservative", "paper"});
    expectUnknownTypeListsChoices(dir, "solid { type pseudoSpring; springStrain { type principal; } }\n",
                                  {"elongation", "particleStrain"});
}

TEST(SolverSettings, solidWallContactIsOffByDefaultAndSelectable)
{
    ScratchDirectory dir("settingsWallContact");
    writeCase(dir, "hOverDp 1.3;\n");
    EXPECT_FALSE(readSolverSettings(dir.str()).solid.wallContact);
    writeCase(dir, "solid { type pseudoSpring; wallContact { type noPenetration; } }\n");
    EXPECT_TRUE(readSolverSettings(dir.str()).solid.wallContact);
    expectUnknownTypeListsChoices(dir, "solid { type pseudoSpring; wallContact { type stick; } }\n",
                                  {"noPenetration", "none"});
}
