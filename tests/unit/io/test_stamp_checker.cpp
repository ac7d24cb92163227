#include <gtest/gtest.h>

#include <vector>

#include "slamnav/io/StampChecker.h"

using namespace slamnav::io;

namespace {
struct CheckRun {
  std::vector<double> kept;
  std::vector<StampIssue> issues;
};

/// Value checks on arrival, then order checks (the input is already time-ordered here).
CheckRun run(StampPolicy policy, const std::vector<double>& stamps) {
  StampChecker c("LASER", policy, 1.0);
  CheckRun r;
  for (std::size_t i = 0; i < stamps.size(); ++i) {
    StampVerdict v = c.checkValue(stamps[i], i);
    if (v.problem) r.issues.push_back(*v.problem);
    if (!v.keep) continue;
    const StampVerdict o = c.checkOrder(v.stamp_s, i);
    if (o.problem) r.issues.push_back(*o.problem);
    if (o.gap) r.issues.push_back(*o.gap);
    if (o.keep) r.kept.push_back(o.stamp_s);
  }
  return r;
}
}  // namespace

TEST(StampChecker, DropRemovesBadStampsAndReportsEachWithItsRecord) {
  const CheckRun r = run(StampPolicy::Drop, {1.0, 1.1, 0.0, -5.0, 1.2, 1.2, 3.0});
  EXPECT_EQ(r.kept, (std::vector<double>{1.0, 1.1, 1.2, 3.0}));
  ASSERT_EQ(r.issues.size(), 4u);
  EXPECT_EQ(r.issues[0].type, StampIssueType::Zero);
  EXPECT_EQ(r.issues[0].record, 2u);
  EXPECT_EQ(r.issues[1].type, StampIssueType::Negative);
  EXPECT_EQ(r.issues[1].record, 3u);
  EXPECT_EQ(r.issues[2].type, StampIssueType::NonIncreasing);
  EXPECT_EQ(r.issues[2].record, 5u);
  EXPECT_EQ(r.issues[2].action, "dropped");
  EXPECT_EQ(r.issues[3].type, StampIssueType::Gap);
  EXPECT_EQ(r.issues[3].record, 6u);
  EXPECT_DOUBLE_EQ(r.issues[3].previous_s, 1.2);
}

TEST(StampChecker, KeepDeliversEverythingButStillReports) {
  const CheckRun r = run(StampPolicy::Keep, {1.0, 1.1, 1.1, 0.0});
  EXPECT_EQ(r.kept.size(), 4u);
  ASSERT_EQ(r.issues.size(), 3u);  // duplicate; zero on arrival; zero is then non-increasing too
  EXPECT_EQ(r.issues[0].action, "kept");
}

TEST(StampChecker, RepairMovesBadStampsOneTypicalPeriodOn) {
  const CheckRun r = run(StampPolicy::Repair, {1.0, 1.1, 1.2, 1.2, 0.0, 1.5});
  ASSERT_EQ(r.kept.size(), 6u);
  for (std::size_t i = 1; i < r.kept.size(); ++i) EXPECT_GT(r.kept[i], r.kept[i - 1]) << i;
  EXPECT_NEAR(r.kept[3], 1.3, 1e-9);  // duplicate of 1.2 -> 1.2 + 0.1
  EXPECT_NEAR(r.kept[4], 1.3, 0.2);   // zero -> previous good arrival + period
}

TEST(StampChecker, RepairWithoutAPreviousStampDrops) {
  const CheckRun r = run(StampPolicy::Repair, {0.0, 1.0});
  EXPECT_EQ(r.kept, (std::vector<double>{1.0}));
  ASSERT_EQ(r.issues.size(), 1u);
  EXPECT_EQ(r.issues[0].action, "dropped");
}
