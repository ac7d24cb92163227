#include <gtest/gtest.h>

#include "slamnav/common/Error.h"
#include "slamnav/eval/Relations.h"

using namespace slamnav;
using common::Pose2;

namespace {
eval::Trajectory circle(int n) {
  eval::Trajectory t;  // yaw sweeps through +-pi many times
  for (int i = 0; i < n; ++i) t.appendPlanar(i * 0.5, Pose2(5 * std::cos(0.3 * i), 5 * std::sin(0.3 * i), 0.3 * i + M_PI / 2));
  return t;
}
}  // namespace

TEST(Relations, ExactRelationsGiveZeroAndErrorsAreMeasured) {
  const auto gt = circle(40);
  std::vector<eval::Relation> rel;
  for (std::size_t i = 0; i + 3 < gt.size(); ++i)
    rel.push_back({gt[i].stamp_s, gt[i + 3].stamp_s, common::between(gt[i].planar(), gt[i + 3].planar()), 0});
  const eval::LookupTolerance tol;
  const auto zero = eval::computeRelationsError(gt, rel, tol);
  EXPECT_EQ(zero.used, rel.size());
  EXPECT_EQ(zero.missed, 0u);
  EXPECT_LT(zero.translation_m.max, 1e-9);
  EXPECT_LT(zero.rotation_deg.max, 1e-7);

  // Perturb every reference by 0.1 m lateral and 2 deg: the metric reports exactly that.
  auto biased = rel;
  for (auto& r : biased) r.T_1_2 = r.T_1_2 * Pose2(0, 0.1, 2 * M_PI / 180);
  const auto e = eval::computeRelationsError(gt, biased, tol);
  EXPECT_NEAR(e.translation_m.mean, 0.1, 1e-9);
  EXPECT_NEAR(e.translation_m.std, 0.0, 1e-6);
  EXPECT_NEAR(e.rotation_deg.mean, 2.0, 1e-7);
  EXPECT_NEAR(e.rotation_sq_mean_deg2, 4.0, 1e-6);
  ASSERT_EQ(e.used_relations.size(), rel.size());
  const std::string text = eval::formatRelationErrors(e, biased);
  EXPECT_NE(text.find("0.000000 1.500000 0.100000 2.0000\n"), std::string::npos) << text.substr(0, 200);
}

TEST(Relations, AngleWrapIsSmallError) {
  eval::Trajectory est;
  est.appendPlanar(1.0, Pose2(0, 0, 179.5 * M_PI / 180));
  est.appendPlanar(2.0, Pose2(0, 0, -179.5 * M_PI / 180));  // turned +1 deg across the wrap
  // Reference says -359 deg == +1 deg... written as a large negative yaw.
  const std::vector<eval::Relation> rel = {{1.0, 2.0, Pose2(0, 0, -359.0 * M_PI / 180), 0},
                                           {1.0, 2.0, Pose2(0, 0, 3.0 * M_PI / 180), 0}};
  const auto e = eval::computeRelationsError(est, rel, {});
  ASSERT_EQ(e.used, 2u);
  EXPECT_NEAR(e.rotation_deg.min, 0.0, 1e-7);
  EXPECT_NEAR(e.rotation_deg.max, 2.0, 1e-7);
}

TEST(Relations, InterpolatesAndCountsMisses) {
  eval::Trajectory est;
  est.appendPlanar(0.0, Pose2(0, 0, 0));
  est.appendPlanar(1.0, Pose2(1, 0, 0));
  est.appendPlanar(10.0, Pose2(10, 0, 0));
  const std::vector<eval::Relation> rel = {
      {0.25, 0.75, Pose2(0.5, 0, 0), 0},  // both interpolated
      {0.5, 5.0, Pose2(4.5, 0, 0), 0},    // 5.0 is inside a 9 s gap
      {-1.0, 0.5, Pose2(1.5, 0, 0), 0}};  // before the start
  const auto e = eval::computeRelationsError(est, rel, {1e-4, 1.0});
  EXPECT_EQ(e.relations, 3u);
  EXPECT_EQ(e.used, 1u);
  EXPECT_EQ(e.missed, 2u);
  EXPECT_LT(e.translation_m.max, 1e-12);
}

TEST(Relations, ParserIsStrict) {
  const auto ok = eval::parseRelations("1.5 2.5 0.1 0.2 0 0 0 0.3\n", "r");
  ASSERT_EQ(ok.size(), 1u);
  EXPECT_DOUBLE_EQ(ok[0].T_1_2.yaw, 0.3);
  EXPECT_EQ(ok[0].line, 1u);
  auto errorOf = [](const std::string& t) {
    try {
      eval::parseRelations(t, "a.relations");
    } catch (const common::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(errorOf("\n1 2 0 0 0 0 0\n").find("a.relations: line 2: expected 8 numbers"), std::string::npos);
  EXPECT_NE(errorOf("1 2 0 0 0.5 0 0 0\n").find("line 1: non-planar"), std::string::npos);
}
