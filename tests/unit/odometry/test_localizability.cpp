// Localizability-based degeneracy on real scans (radish ACES, real wheel
// odometry, 5 Hz): the featureless central corridor (its second traversal,
// scans 5040..5330) is flagged along its axis and the odometry keeps the
// wheel's length there; an open stretch (scans 651..925) is not flagged.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "CarmenLog.h"
#include "slamnav/odometry/LidarOdometry.h"
#include "slamnav/odometry/Localizability2D.h"
#include "slamnav/odometry/ScanPreprocessor.h"

using namespace slamnav;
using namespace slamnav::odometry;

namespace {
// Off by default (see MatcherParams): with it, ACES' corridors keep their length
// but the simulated-odometry CARMEN logs lose accuracy (docs/benchmarks.md).
constexpr double kMinSupport = 10;

const std::vector<test::CarmenScan>& acesScans() {
  static const auto scans = test::readFlaser(std::string(SLAMNAV_SHARED_DATASETS) + "/radish/aces.clf.gz", 5330);
  return scans;
}

struct OdoRun {
  std::vector<OdometryResult> results;
  std::vector<common::Pose2> wheel;
};

OdoRun runOdometry(std::size_t first, std::size_t last, const MatcherParams& m) {
  const auto& scans = acesScans();
  LidarOdometry odo(OdometryParams{}, m);
  const PreprocessParams pre;
  OdoRun run;
  for (std::size_t i = first; i < last; ++i) {
    std::optional<common::Pose2> inc;
    if (i > first) inc = common::between(scans[i - 1].T_odom_base, scans[i].T_odom_base);
    run.results.push_back(odo.registerFrame(preprocessScan(test::toPolar(scans[i]), pre), scans[i].stamp_s, inc));
    run.wheel.push_back(scans[i].T_odom_base);
  }
  return run;
}

double distance(const common::Pose2& a, const common::Pose2& b) { return std::hypot(a.x - b.x, a.y - b.y); }
}  // namespace

TEST(Localizability2D, AcesCorridorIsFlaggedAlongItsAxisAndKeepsTheWheelLength) {
  ASSERT_EQ(acesScans().size(), 5330u);
  MatcherParams with;
  with.degeneracy_min_support = kMinSupport;
  MatcherParams without = with;
  without.degeneracy_min_support = 0;
  const std::size_t first = 5040, last = 5330;
  const OdoRun a = runOdometry(first, last, with), b = runOdometry(first, last, without);
  // The featureless part: scans 5110..5260 (driving along the corridor).
  int flagged = 0, along_axis = 0, n = 0;
  for (std::size_t i = 5110 - first; i < 5260 - first; ++i, ++n) {
    const MatchResult& m = a.results[i].match;
    if (m.degenerate_dims == 0) continue;
    ++flagged;
    if (std::abs(m.weak_axis.x()) > 0.9) ++along_axis;  // the robot drives along its x axis
  }
  // Corridor length: the lidar odometry vs the wheels (within 0.4 % of the ground truth here).
  const std::size_t i0 = 5100 - first, i1 = 5270 - first;
  const double wheel_m = distance(a.wheel[i0], a.wheel[i1]);
  const double with_m = distance(a.results[i0].T_odom_base, a.results[i1].T_odom_base);
  const double without_m = distance(b.results[i0].T_odom_base, b.results[i1].T_odom_base);
  std::cout << "ACES corridor: flagged " << flagged << " / " << n << " (" << along_axis << " along the axis); length "
            << "wheel " << wheel_m << " m, localizability " << with_m << " m, eigenvalue ratio only " << without_m
            << " m\n";
  EXPECT_GE(flagged, 0.8 * n);
  EXPECT_GE(along_axis, 0.95 * flagged);
  EXPECT_NEAR(with_m / wheel_m, 1.0, 0.03);
  EXPECT_LT(without_m / wheel_m, 0.95);  // the eigenvalue ratio alone lets the matcher shorten it
}

TEST(Localizability2D, AcesOpenStretchIsNotFlagged) {
  MatcherParams with;
  with.degeneracy_min_support = kMinSupport;
  const OdoRun a = runOdometry(651, 925, with);
  int flagged = 0, registered = 0;
  for (const auto& r : a.results) {
    flagged += r.match.degenerate_dims > 0;
    registered += r.registered;
  }
  std::cout << "ACES open stretch: flagged " << flagged << " / " << a.results.size() << "\n";
  EXPECT_GE(registered, int(a.results.size()) - 3);
  EXPECT_LE(flagged, 0.02 * double(a.results.size()));
}

// Synthetic: a wall pair (corridor) supports only the cross-corridor axis; a
// corner adds the missing one.
TEST(Localizability2D, CountsPairsAlignedWithEachAxis) {
  Points2 corridor, corner;
  for (double x = -5; x <= 5; x += 0.05) {
    corridor.push_back({x, 1.0});
    corridor.push_back({x, -1.0});
  }
  corner = corridor;
  for (double y = -1; y <= 1; y += 0.05) corner.push_back({5.0, y});
  const MatchTarget t_corridor(corridor), t_corner(corner);
  const Localizability2D a = localizability2D(corridor, t_corridor, {}, 0.3, 0.3, 10);
  EXPECT_EQ(a.degenerate_dims, 1);
  EXPECT_GT(std::abs(a.axes.col(0).x()), 0.99);  // the weak axis is the corridor's
  EXPECT_LT(a.support(0), 1);
  EXPECT_GT(a.support(1), 300);
  const Localizability2D b = localizability2D(corner, t_corner, {}, 0.3, 0.3, 10);
  EXPECT_EQ(b.degenerate_dims, 0);
  EXPECT_GE(b.support(0), 30);
}
