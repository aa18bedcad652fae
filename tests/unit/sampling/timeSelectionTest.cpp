#include "sampling/timeSelection.H"
#include "syntheticCase.H"
#include <gtest/gtest.h>

using namespace sph;
using namespace sph::test;

namespace
{
std::vector<std::string> selected(const ScratchDirectory& dir, const TimeSelection& sel)
{
    std::vector<std::string> names;
    for (const auto& t : selectTimes(dir.str(), sel)) names.push_back(t.second);
    return names;
}

struct FourTimes : ::testing::Test
{
    ScratchDirectory dir{"timeSelection"};
    void SetUp() override
    {
        for (double t : {0.0, 0.1, 0.2, 0.3, 1e-05}) writeTime(dir, t, lattice({0, 0, 0}, 1, 1, 1, 0.01, ParticleKind::fluid, 0, 0));
    }
};

using Names = std::vector<std::string>;
}

TEST(TimeSelection, parsesRangesValuesAndLists)
{
    const TimeSelection a = parseTimeSelection("0.1:0.2");
    ASSERT_EQ(a.items.size(), 1u);
    EXPECT_FALSE(a.items[0].single);
    EXPECT_TRUE(a.items[0].hasLower && a.items[0].hasUpper);
    EXPECT_EQ(a.items[0].lower, 0.1);
    EXPECT_EQ(a.items[0].upper, 0.2);

    const TimeSelection b = parseTimeSelection(":0.2");
    EXPECT_FALSE(b.items[0].hasLower);
    EXPECT_TRUE(b.items[0].hasUpper);
    const TimeSelection c = parseTimeSelection("0.1:");
    EXPECT_TRUE(c.items[0].hasLower);
    EXPECT_FALSE(c.items[0].hasUpper);
    const TimeSelection d = parseTimeSelection("0.1");
    EXPECT_TRUE(d.items[0].single);
    EXPECT_EQ(parseTimeSelection("0, 0.2:0.3,1e-5").items.size(), 3u);
    EXPECT_TRUE(parseTimeSelection("", true).latestTime);
}

TEST(TimeSelection, badItemsAreErrorsNamingThem)
{
    EXPECT_NE(errorOf([] { parseTimeSelection("0.1:abc"); }).find("'0.1:abc'"), std::string::npos);
    EXPECT_NE(errorOf([] { parseTimeSelection("0.3:0.1"); }).find("'0.3:0.1'"), std::string::npos);
    EXPECT_NE(errorOf([] { parseTimeSelection(":"); }).find("Bad -time"), std::string::npos);
    EXPECT_NE(errorOf([] { parseTimeSelection(""); }).find("-time needs"), std::string::npos);
}

TEST_F(FourTimes, selectsLikeOpenFoam)
{
    EXPECT_EQ(selected(dir, TimeSelection{}), (Names{"0", "1e-05", "0.1", "0.2", "0.3"}));
    EXPECT_EQ(selected(dir, parseTimeSelection("0.1:0.2")), (Names{"0.1", "0.2"}));
    EXPECT_EQ(selected(dir, parseTimeSelection(":0.1")), (Names{"0", "1e-05", "0.1"}));
    EXPECT_EQ(selected(dir, parseTimeSelection("0.2:")), (Names{"0.2", "0.3"}));
    EXPECT_EQ(selected(dir, parseTimeSelection("0.14")), (Names{"0.1"}));  // closest time
    EXPECT_EQ(selected(dir, parseTimeSelection("0.3,0")), (Names{"0", "0.3"}));  // time order
    EXPECT_EQ(selected(dir, parseTimeSelection("", true)), (Names{"0.3"}));
    EXPECT_EQ(selected(dir, parseTimeSelection("0", true)), (Names{"0", "0.3"}));
}

TEST_F(FourTimes, emptySelectionListsTheTimes)
{
    const std::string e = errorOf([&] { selectTimes(dir.str(), parseTimeSelection("0.5:0.6")); });
    EXPECT_NE(e.find("matches none"), std::string::npos) << e;
    EXPECT_NE(e.find(" 0 1e-05 0.1 0.2 0.3"), std::string::npos) << e;
}

TEST(TimeSelection, missingCaseAndEmptyCaseAreErrors)
{
    EXPECT_NE(errorOf([] { selectTimes("/nonexistent/case", TimeSelection{}); }).find("does not exist"), std::string::npos);
    ScratchDirectory dir("timeSelectionEmpty");
    EXPECT_NE(errorOf([&] { selectTimes(dir.str(), TimeSelection{}); }).find("no time folder"), std::string::npos);
}
