// Dual-magnetometer voting: agreement (average / primary), one unit dead, disagreement
// resolved by history (and the blame counter), unresolved without history, none valid.
#include "drivers/magnetometer/mag_voter.hpp"

#include <gtest/gtest.h>

using adcs::drivers::MagCounts;
using adcs::drivers::MagVote;
using adcs::drivers::MagVoter;
using adcs::drivers::MagVoterConfig;

namespace {
MagCounts s(std::int32_t x, std::int32_t y, std::int32_t z, adcs::TimeUs t, bool valid = true) {
  MagCounts m{};
  m.b_B[0] = x;
  m.b_B[1] = y;
  m.b_B[2] = z;
  m.t_us = t;
  m.valid = valid;
  m.error = valid ? adcs::drivers::MagError::kNone : adcs::drivers::MagError::kIo;
  return m;
}
}  // namespace

TEST(MagVoter, AgreeingUnitsAreAveragedWithRounding) {
  MagVoter v;
  const auto o = v.vote(s(300, -201, 11, 100), s(310, -200, 12, 100));
  ASSERT_TRUE(o.valid);
  EXPECT_EQ(v.last_vote(), MagVote::kAverage);
  EXPECT_EQ(o.b_B[0], 305);
  EXPECT_EQ(o.b_B[1], -201);  // −200.5 rounds away from zero
  EXPECT_EQ(o.b_B[2], 12);    // 11.5 -> 12
  EXPECT_EQ(v.faults().agree, 1U);
}

TEST(MagVoter, PrimaryModeTakesUnitA) {
  MagVoterConfig c{};
  c.average = false;
  MagVoter v(c);
  const auto o = v.vote(s(300, 0, 0, 100), s(440, 0, 0, 100));  // 140 counts apart: agree
  EXPECT_EQ(v.last_vote(), MagVote::kPrimary);
  EXPECT_EQ(o.b_B[0], 300);
}

TEST(MagVoter, OneDeadUnitUsesTheOther) {
  MagVoter v;
  auto o = v.vote(s(0, 0, 0, 100, false), s(1, 2, 3, 100));
  ASSERT_TRUE(o.valid);
  EXPECT_EQ(v.last_vote(), MagVote::kSingleB);
  EXPECT_EQ(o.b_B[2], 3);
  o = v.vote(s(4, 5, 6, 200), s(0, 0, 0, 200, false));
  EXPECT_EQ(v.last_vote(), MagVote::kSingleA);
  EXPECT_EQ(o.b_B[0], 4);
  EXPECT_EQ(v.faults().single, 2U);
}

TEST(MagVoter, DisagreementResolvedByHistoryBlamesTheOutlier) {
  MagVoter v;
  ASSERT_TRUE(v.vote(s(300, 100, -400, 0), s(302, 98, -402, 0)).valid);
  // B jumps by 400 counts (40 uT) on x, A moves by 3: A is consistent with history.
  const auto o = v.vote(s(304, 101, -401, 100000), s(700, 100, -400, 100000));
  ASSERT_TRUE(o.valid);
  EXPECT_EQ(v.last_vote(), MagVote::kPickedA);
  EXPECT_EQ(o.b_B[0], 304);
  EXPECT_EQ(v.faults().blamed[1], 1U);
  EXPECT_EQ(v.faults().blamed[0], 0U);
  // Now A is the bad one.
  const auto o2 = v.vote(s(0, 101, -401, 200000), s(306, 101, -401, 200000));
  EXPECT_EQ(v.last_vote(), MagVote::kPickedB);
  EXPECT_EQ(o2.b_B[0], 306);
  EXPECT_EQ(v.faults().blamed[0], 1U);
  EXPECT_EQ(v.faults().disagree_resolved, 2U);
}

TEST(MagVoter, DisagreementWithoutUsableHistoryIsInvalid) {
  MagVoter v;
  auto o = v.vote(s(300, 0, 0, 0), s(500, 0, 0, 0));  // 200 > 150 apart, no history at all
  EXPECT_FALSE(o.valid);
  EXPECT_EQ(v.last_vote(), MagVote::kUnresolved);
  ASSERT_TRUE(v.vote(s(300, 0, 0, 100000), s(300, 0, 0, 100000)).valid);
  o = v.vote(s(300, 0, 0, 500000), s(500, 0, 0, 500000));  // history 400 ms old (> 300 ms)
  EXPECT_FALSE(o.valid);
  o = v.vote(s(600, 0, 0, 600000), s(0, 0, 0, 600000));  // both far from the last output
  EXPECT_FALSE(o.valid);
  EXPECT_EQ(v.faults().disagree_unresolved, 3U);
}

TEST(MagVoter, NoValidUnit) {
  MagVoter v;
  const auto o = v.vote(s(0, 0, 0, 5, false), s(0, 0, 0, 7, false));
  EXPECT_FALSE(o.valid);
  EXPECT_EQ(v.last_vote(), MagVote::kNone);
  EXPECT_EQ(o.t_us, 7U);
  EXPECT_EQ(v.faults().none, 1U);
}

TEST(MagVoter, MaxAxisDiffSaturates) {
  const std::int32_t a[3] = {0x7FFFFFFF, 0, 0};
  const std::int32_t b[3] = {-0x7FFFFFFF, 0, 0};
  EXPECT_EQ(MagVoter::max_axis_diff(a, b), 0x7FFFFFFF);
  const std::int32_t c[3] = {1, -7, 3};
  const std::int32_t d[3] = {0, 0, 0};
  EXPECT_EQ(MagVoter::max_axis_diff(c, d), 7);
}
