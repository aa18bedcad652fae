#include "caseIO/stateFile.H"
#include "caseIO/timeDirectories.H"
#include "caseIO/xdmfSeries.H"
#include "scratchDirectory.H"
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace sph;

namespace
{
void writeTime(const test::ScratchDirectory& dir, double t, std::size_t n, bool withPosition = true)
{
    ParticleFields p(n);
    if (withPosition) p.add<float>("position", 3);
    p.add<float>("pressure");
    p.add<double>("velocity", 3);
    p.add<float>("stress", 6);
    p.add<float>("F", 9);
    p.add<double>("quaternion", 4);
    p.add<std::int8_t>("kind");
    p.add<std::int32_t>("body");
    p.add<std::int64_t>("id");
    StateMetadata m;
    m.time = t;
    fs::create_directories(dir.path() / timeName(t));
    writeState(stateFilePath(dir.str(), timeName(t)), p, m);
}

std::string readText(const std::string& path)
{
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::size_t occurrences(const std::string& text, const std::string& what)
{
    std::size_t n = 0;
    for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
    return n;
}
}

TEST(XdmfSeries, indexesEveryTimeAndFieldWithRelativePaths)
{
    test::ScratchDirectory dir("xdmf");
    writeTime(dir, 0, 10);
    writeTime(dir, 0.05, 7);
    fs::create_directories(dir.path() / "system");
    writeXdmfSeries(dir.str(), "case.xdmf");

    const std::string x = readText(dir / "case.xdmf");
    EXPECT_FALSE(fs::exists(dir / "case.xdmf.tmp"));
    EXPECT_EQ(occurrences(x, "CollectionType=\"Temporal\""), 1u);
    EXPECT_EQ(occurrences(x, "GridType=\"Uniform\""), 2u);
    EXPECT_EQ(occurrences(x, "<Time Value=\"0\"/>"), 1u);
    EXPECT_EQ(occurrences(x, "<Time Value=\"0.05\"/>"), 1u);
    EXPECT_EQ(occurrences(x, "TopologyType=\"Polyvertex\" NumberOfElements=\"10\""), 1u);
    EXPECT_EQ(occurrences(x, "TopologyType=\"Polyvertex\" NumberOfElements=\"7\""), 1u);
    EXPECT_EQ(occurrences(x, "<Attribute "), 18u);
    EXPECT_EQ(occurrences(x, ">0.05/particles.h5:/fields/pressure</DataItem>"), 1u);
    EXPECT_EQ(occurrences(x, ">0/particles.h5:/fields/position</DataItem>"), 2u);  // geometry + attribute
    EXPECT_EQ(occurrences(x, "Name=\"stress\" AttributeType=\"Matrix\""), 2u);
    EXPECT_EQ(occurrences(x, "Name=\"F\" AttributeType=\"Tensor\""), 2u);
    EXPECT_EQ(occurrences(x, "Name=\"velocity\" AttributeType=\"Vector\""), 2u);
    EXPECT_EQ(occurrences(x, "Name=\"quaternion\" AttributeType=\"Matrix\""), 2u);
    EXPECT_EQ(occurrences(x, "Name=\"id\" AttributeType=\"Scalar\""), 2u);
    EXPECT_EQ(occurrences(x, "NumberType=\"Char\" Precision=\"1\" Dimensions=\"7\""), 1u);
    EXPECT_EQ(occurrences(x, "NumberType=\"Int\" Precision=\"8\" Dimensions=\"10\""), 1u);
    EXPECT_EQ(occurrences(x, "NumberType=\"Float\" Precision=\"8\" Dimensions=\"7 3\""), 1u);
    EXPECT_EQ(occurrences(x, "NumberType=\"Float\" Precision=\"4\" Dimensions=\"10 6\""), 1u);
}

TEST(XdmfSeries, stateWithoutPositionOrCaseWithoutTimesIsAnError)
{
    test::ScratchDirectory dir("xdmfErrors");
    EXPECT_THROW(writeXdmfSeries(dir.str(), "case.xdmf"), FatalError);
    writeTime(dir, 0, 3, false);
    try
    {
        writeXdmfSeries(dir.str(), "case.xdmf");
        FAIL() << "no FatalError";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find("position"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir / "case.xdmf"));
    EXPECT_FALSE(fs::exists(dir / "case.xdmf.tmp"));
}

TEST(XdmfSeries, entryFileIsNamedAfterTheCaseFolder)
{
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "sphXdmfName" / "damBreak3D";
    fs::create_directories(dir);
    EXPECT_EQ(xdmfFileName(dir.string()), "damBreak3D.xdmf");
    EXPECT_EQ(xdmfFileName(dir.string() + "/"), "damBreak3D.xdmf");
    EXPECT_EQ(xdmfFileName((dir / ".").string()), "damBreak3D.xdmf");
    const fs::path here = fs::current_path();
    fs::current_path(dir);
    EXPECT_EQ(xdmfFileName("."), "damBreak3D.xdmf");
    fs::current_path(here);
    fs::remove_all(dir.parent_path());
}
