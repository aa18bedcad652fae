#include "caseIO/timeDirectories.H"
#include "scratchDirectory.H"
#include "sphCore/fatalError.H"
#include <gtest/gtest.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

namespace fs = std::filesystem;
using namespace sph;

namespace
{
// a time folder with a (content-free) state file, or with other files only
void makeTime(const test::ScratchDirectory& dir, const std::string& name, const std::string& file = stateFileName)
{
    fs::create_directories(dir.path() / name);
    std::ofstream(dir.path() / name / file) << "x";
}

std::vector<std::string> names(const std::vector<std::pair<double, std::string>>& times)
{
    std::vector<std::string> n;
    for (const auto& t : times) n.push_back(t.second);
    return n;
}
}

TEST(TimeName, openFoamGeneralFormat)
{
    EXPECT_EQ(timeName(0), "0");
    EXPECT_EQ(timeName(-0.0), "0");
    EXPECT_EQ(timeName(0.05), "0.05");
    EXPECT_EQ(timeName(1e-5), "1e-05");
    EXPECT_EQ(timeName(1.5), "1.5");
    EXPECT_EQ(timeName(2), "2");
    EXPECT_EQ(timeName(100), "100");
    EXPECT_EQ(timeName(1e6), "1e+06");
    EXPECT_EQ(timeName(-0.5), "-0.5");
    EXPECT_EQ(timeName(0.1 + 0.2), "0.3");
    EXPECT_EQ(timeName(3 * 0.1), "0.3");
    EXPECT_EQ(timeName(123456.7), "123457");
    EXPECT_EQ(timeName(0.000123456789), "0.000123457");
    EXPECT_EQ(timeName(0.00123456, 3), "0.00123");
    EXPECT_EQ(timeName(0.1 + 0.2, 17), "0.30000000000000004");
    EXPECT_EQ(timeName(1.0 / 3.0, 10), "0.3333333333");
}

TEST(TimeName, rejectsNonFiniteTimeAndBadPrecision)
{
    EXPECT_THROW(timeName(std::numeric_limits<double>::quiet_NaN()), FatalError);
    EXPECT_THROW(timeName(std::numeric_limits<double>::infinity()), FatalError);
    EXPECT_THROW(timeName(1, 0), FatalError);
    EXPECT_THROW(timeName(1, 18), FatalError);
}

TEST(TimeDirectories, stateFilePathJoinsCaseTimeAndFile)
{
    EXPECT_EQ(stateFilePath("run/dam", "0.05"), "run/dam/0.05/particles.h5");
}

TEST(TimeDirectories, listsNumericFoldersWithAStateInTimeOrder)
{
    test::ScratchDirectory dir("listTimes");
    for (const char* t : {"0.1", "0.05", "1e-05", "0", "2.5e+01"}) makeTime(dir, t);
    makeTime(dir, "constant");
    makeTime(dir, "system");
    makeTime(dir, "postProcessing");
    makeTime(dir, "inf");
    makeTime(dir, "nan");
    makeTime(dir, "0x10");
    makeTime(dir, "1.5", "other.h5");
    makeTime(dir, "3", std::string(stateFileName) + ".tmp");  // killed while writing
    fs::create_directories(dir.path() / "4");
    std::ofstream(dir.path() / "7") << "a file, not a folder";

    const auto times = listTimes(dir.str());
    EXPECT_EQ(names(times), (std::vector<std::string>{"0", "1e-05", "0.05", "0.1", "2.5e+01"}));
    EXPECT_EQ(times[1].first, 1e-5);
    EXPECT_EQ(times[4].first, 25.0);
    EXPECT_EQ(latestTime(dir.str()), std::make_pair(25.0, std::string("2.5e+01")));
}

TEST(TimeDirectories, caseWithoutTimesOrWithoutDirectoryIsAnError)
{
    test::ScratchDirectory dir("noTimes");
    makeTime(dir, "constant");
    EXPECT_TRUE(listTimes(dir.str()).empty());
    try
    {
        latestTime(dir.str());
        FAIL() << "no FatalError";
    }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find(dir.str()), std::string::npos) << e.what();
    }
    EXPECT_THROW(listTimes(dir / "absent"), FatalError);
}

