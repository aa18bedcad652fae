#include "sampling/referenceData.H"
#include "syntheticCase.H"
#include <gtest/gtest.h>
#include <cstdlib>

using namespace sph;
using namespace sph::test;

TEST(ReferenceCsv, readsColumnsSkippingCommentsAndEmptyCells)
{
    ScratchDirectory dir("referenceCsv");
    writeFile(dir, "ref.csv", "# a comment, with commas\n\nZ,T,T_lethe\n1.0,0.0,0.0\n1.11, 0.41 ,0.41\n3.89,3.11,\n");
    const Curve c = readReferenceCsv(dir / "ref.csv", "T_lethe", "Z", {});
    EXPECT_EQ(c.x, (std::vector<double>{0.0, 0.41}));
    EXPECT_EQ(c.y, (std::vector<double>{1.0, 1.11}));
    const Curve all = readReferenceCsv(dir / "ref.csv", "T", "Z", {});
    EXPECT_EQ(all.x.size(), 3u);
}

// a file with a text column that tells the rows apart (the Antoci gate file:
// component,t_s,disp_m with component x or y)
TEST(ReferenceCsv, selectKeepsTheRowsWhoseTextCellMatches)
{
    ScratchDirectory dir("referenceCsvSelect");
    writeFile(dir, "gate.csv", "component,t_s,disp_m\nx,0.0,0.001\nx,0.04,0.013\ny,0.0,-0.0003\ny,0.04,0.0006\n");
    const Curve x = readReferenceCsv(dir / "gate.csv", "t_s", "disp_m", {}, {{"component", "x"}});
    EXPECT_EQ(x.x, (std::vector<double>{0.0, 0.04}));
    EXPECT_EQ(x.y, (std::vector<double>{0.001, 0.013}));
    const Curve y = readReferenceCsv(dir / "gate.csv", "t_s", "disp_m", {}, {{"component", "y"}});
    EXPECT_EQ(y.y, (std::vector<double>{-0.0003, 0.0006}));
    const std::string e = errorOf([&] { readReferenceCsv(dir / "gate.csv", "t_s", "disp_m", {}, {{"part", "x"}}); });
    EXPECT_NE(e.find("no column 'part' to select rows by"), std::string::npos) << e;
    const ReferenceSpec spec = readReferenceSpec(
        Dictionary::parseString("file gate.csv; xColumn t_s; yColumn disp_m; select { component y; }"), dir / "");
    ASSERT_EQ(spec.select.size(), 1u);
    EXPECT_EQ(spec.select[0], (std::pair<std::string, std::string>("component", "y")));
}

TEST(ReferenceCsv, malformedLinesAreErrorsAtFileAndLine)
{
    ScratchDirectory dir("referenceCsvBad");
    writeFile(dir, "bad.csv", "Z,T\n1,0\n1.2,zero\n");
    const std::string e = errorOf([&] { readReferenceCsv(dir / "bad.csv", "T", "Z", {}); });
    EXPECT_NE(e.find("'zero' is not a number"), std::string::npos) << e;
    EXPECT_NE(e.find("bad.csv:3"), std::string::npos) << e;

    writeFile(dir, "cells.csv", "# header next\nZ,T\n1,0,7\n");
    const std::string c = errorOf([&] { readReferenceCsv(dir / "cells.csv", "T", "Z", {}); });
    EXPECT_NE(c.find("cells.csv:3"), std::string::npos) << c;
    EXPECT_NE(c.find("3 cells, the header 2"), std::string::npos) << c;

    const SourceLocation dictAt{"probeHistoryDict", 12, 14};
    const std::string u = errorOf([&] { readReferenceCsv(dir / "cells.csv", "X", "Z", dictAt); });
    EXPECT_NE(u.find("no column 'X'; its columns are: Z T"), std::string::npos) << u;
    EXPECT_NE(u.find("probeHistoryDict:12-14"), std::string::npos) << u;
    EXPECT_NE(errorOf([&] { readReferenceCsv(dir / "missing.csv", "T", "Z", dictAt); }).find("probeHistoryDict:12"),
              std::string::npos);
}

TEST(ReferenceSpec, expandsVariablesAndCaseRelativePaths)
{
    ::setenv("SPH_SAMPLING_TEST_DIR", "/data/validation", 1);
    const Dictionary d = Dictionary::parseString(
        "file \"${SPH_SAMPLING_TEST_DIR}/mm.csv\"; xColumn T; yColumn Z; xScale #eval{ 2*3 }; yScale 0.5;", "dict");
    const ReferenceSpec r = readReferenceSpec(d, "/cases/dam");
    EXPECT_EQ(r.file, "/data/validation/mm.csv");
    EXPECT_EQ(r.xScale, 6);
    EXPECT_EQ(r.yScale, 0.5);
    EXPECT_EQ(r.title, "mm.csv");
    EXPECT_EQ(expandPath("constant/v.csv", "/cases/dam", d, "file"), "/cases/dam/constant/v.csv");
    EXPECT_EQ(expandPath("$FOAM_CASE/constant/v.csv", "/cases/dam", d, "file"), "/cases/dam/constant/v.csv");
    ::unsetenv("SPH_SAMPLING_TEST_UNSET");
    const std::string e = errorOf([&] { expandPath("$SPH_SAMPLING_TEST_UNSET/x", "/c", d, "file"); });
    EXPECT_NE(e.find("'SPH_SAMPLING_TEST_UNSET'"), std::string::npos) << e;
    EXPECT_NE(e.find("dict:1"), std::string::npos) << e;
}
