#include "sim/experiment/proportion_statistics.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace corridor::sim {
namespace {

// Reference values computed outside this code: Wilson from the closed form in python3, Fisher
// with exact rationals (fractions.Fraction and math.comb) summed over all tables with the margins.

TEST(ProportionStatistics, WilsonMatchesReferenceValues) {
  const experiment::ConfidenceInterval daylight = experiment::wilsonInterval(27, 30);
  EXPECT_NEAR(daylight.low, 0.743789174208159, 1e-12);
  EXPECT_NEAR(daylight.high, 0.965400111252666, 1e-12);
  const experiment::ConfidenceInterval sun = experiment::wilsonInterval(3, 30);
  EXPECT_NEAR(sun.low, 0.0345998887473342, 1e-12);
  EXPECT_NEAR(sun.high, 0.256210825791841, 1e-12);
  const experiment::ConfidenceInterval half = experiment::wilsonInterval(5, 10);
  EXPECT_NEAR(half.low, 0.236593090512564, 1e-12);
  EXPECT_NEAR(half.high, 0.763406909487436, 1e-12);
}

TEST(ProportionStatistics, WilsonAtTheEdgesStaysInsideTheUnitInterval) {
  const experiment::ConfidenceInterval none = experiment::wilsonInterval(0, 30);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 0.113513393173969, 1e-12);
  const experiment::ConfidenceInterval all = experiment::wilsonInterval(30, 30);
  EXPECT_NEAR(all.low, 0.886486606826031, 1e-12);
  EXPECT_EQ(all.high, 1.0);
  const experiment::ConfidenceInterval one = experiment::wilsonInterval(1, 1);
  EXPECT_NEAR(one.low, 0.206549314377237, 1e-12);
  EXPECT_EQ(one.high, 1.0);
}

TEST(ProportionStatistics, WilsonOfNoTrialsIsTheWholeInterval) {
  const experiment::ConfidenceInterval ci = experiment::wilsonInterval(0, 0);
  EXPECT_EQ(ci.low, 0.0);
  EXPECT_EQ(ci.high, 1.0);
}

TEST(ProportionStatistics, WilsonWidensWithZ) {
  const experiment::ConfidenceInterval narrow = experiment::wilsonInterval(27, 30, 1.0);
  const experiment::ConfidenceInterval wide = experiment::wilsonInterval(27, 30);
  EXPECT_GT(narrow.low, wide.low);
  EXPECT_LT(narrow.high, wide.high);
}

TEST(ProportionStatistics, FisherTeaTastingIs17Over35) {
  EXPECT_NEAR(experiment::fisherExactTwoSided(3, 4, 1, 4), 17.0 / 35.0, 1e-12);
}

TEST(ProportionStatistics, FisherMatchesExactRationals) {
  // 7/12 vs 2/10: exactly 32/323.
  EXPECT_NEAR(experiment::fisherExactTwoSided(7, 12, 2, 10), 32.0 / 323.0, 1e-12);
  // Table 1's daylight vs direct sunlight, and sunlight vs night.
  EXPECT_NEAR(experiment::fisherExactTwoSided(27, 30, 3, 30), 2.8197328023953485e-10,
              1e-9 * 2.82e-10);
  EXPECT_NEAR(experiment::fisherExactTwoSided(3, 30, 28, 30), 3.1091066753433604e-11,
              1e-9 * 3.11e-11);
  // All against none: 2 / C(60, 30).
  EXPECT_NEAR(experiment::fisherExactTwoSided(0, 30, 30, 30), 1.6911233892144735e-17,
              1e-9 * 1.69e-17);
}

TEST(ProportionStatistics, FisherOfEqualOrNearTablesIsOne) {
  EXPECT_DOUBLE_EQ(experiment::fisherExactTwoSided(28, 30, 28, 30), 1.0);
  EXPECT_DOUBLE_EQ(experiment::fisherExactTwoSided(27, 30, 28, 30), 1.0);
  EXPECT_DOUBLE_EQ(experiment::fisherExactTwoSided(1, 1, 0, 1), 1.0);
  EXPECT_DOUBLE_EQ(experiment::fisherExactTwoSided(0, 0, 0, 5), 1.0);
}

TEST(ProportionStatistics, FisherCountsTablesThatTieWithTheObservedOne) {
  // 1/1 against 4/9: with the margins fixed (5 successes in 10) the two possible tables each
  // have probability C(9,4)/C(10,5) = C(9,5)/C(10,5) = 126/252, so both are "as extreme" and
  // p = 1 in exact arithmetic; lgamma's rounding must not drop the tie (p would be 1/2).
  EXPECT_NEAR(experiment::fisherExactTwoSided(1, 1, 4, 9), 1.0, 1e-12);
  // 1/4 against 4/6: P(x) = C(4,x) C(6,5-x) / 252 = 6, 60, 120, 60, 6 (/252) for x = 0..4; the
  // observed x = 1 ties with x = 3: p = (6 + 60 + 60 + 6) / 252.
  EXPECT_NEAR(experiment::fisherExactTwoSided(1, 4, 4, 6), 132.0 / 252.0, 1e-12);
}

TEST(ProportionStatistics, FisherIsSymmetricInItsGroups) {
  // Equal in exact arithmetic; the sums run in a different order, so allow a few rounding steps.
  EXPECT_NEAR(experiment::fisherExactTwoSided(7, 12, 2, 10),
              experiment::fisherExactTwoSided(2, 10, 7, 12), 1e-14);
  // Swapping success and failure gives the same table, transposed.
  EXPECT_NEAR(experiment::fisherExactTwoSided(7, 12, 2, 10),
              experiment::fisherExactTwoSided(5, 12, 8, 10), 1e-14);
}

TEST(ProportionStatistics, FisherHandlesThousandsOfTrials) {
  const double equal = experiment::fisherExactTwoSided(1500, 3000, 1500, 3000);
  EXPECT_NEAR(equal, 1.0, 1e-9);
  // Exact rational reference; lgamma keeps about 1e-11 of relative accuracy at this size.
  EXPECT_NEAR(experiment::fisherExactTwoSided(1500, 3000, 1600, 3000), 0.010534027832066035, 1e-10);
}

template <typename F>
std::string invalidArgumentMessage(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no exception";
}

TEST(ProportionStatistics, BadCountsNameTheArgument) {
  EXPECT_NE(
      invalidArgumentMessage([] { (void)experiment::wilsonInterval(31, 30); }).find("successes"),
      std::string::npos);
  EXPECT_NE(invalidArgumentMessage([] { (void)experiment::wilsonInterval(0, -1); }).find("trials"),
            std::string::npos);
  EXPECT_NE(invalidArgumentMessage([] { (void)experiment::wilsonInterval(1, 2, 0.0); }).find("z"),
            std::string::npos);
  EXPECT_NE(invalidArgumentMessage([] {
              (void)experiment::fisherExactTwoSided(-1, 3, 0, 3);
            }).find("successes_a"),
            std::string::npos);
  EXPECT_NE(invalidArgumentMessage([] {
              (void)experiment::fisherExactTwoSided(1, 3, 4, 3);
            }).find("successes_b"),
            std::string::npos);
  EXPECT_NE(invalidArgumentMessage([] {
              (void)experiment::fisherExactTwoSided(0, 3, 0, -2);
            }).find("trials_b"),
            std::string::npos);
}

}  // namespace
}  // namespace corridor::sim
