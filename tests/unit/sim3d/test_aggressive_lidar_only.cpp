// Lidar-only odometry through the start of scenarios/3d-aggressive.ini (static, then the
// acceleration ramp that pitches the base up to 3 deg, then the first hairpin), cast by the
// simulator, decoded by libs/io, constant-velocity prediction: the defaults lose the
// translation in the ramp and then fail sweeps in the turn; the opt-in guess search after a troubled sweep with full-weight
// point-to-point pairs ([odometry3d] guess_search_when = after_trouble, [matcher3d]
// point_to_point_weight = 1) registers every sweep and halves the gap (docs/benchmarks.md, odometry3d).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "CastSweeps.h"
#include "slamnav/odometry3d/Deskew.h"
#include "slamnav/odometry3d/LidarOdometry3D.h"
#include "slamnav/odometry3d/Preprocess3D.h"

using namespace slamnav;
using namespace slamnav::sim3d;

namespace {

/// RMS position error (odom = the first pose) of lidar-only odometry: deskew with the last
/// estimated motion to the sweep's middle, constant-velocity prediction (as bench_odometry3d).
double rmsError(const test::CastSweeps& sim, const odometry3d::LidarOdometry3DParams& p, int& failed) {
  odometry3d::LidarOdometry3D odo(p);
  Eigen::Isometry3d prev = Eigen::Isometry3d::Identity(), delta = Eigen::Isometry3d::Identity();
  double dt = 0.1, last = NAN, se = 0;
  failed = 0;
  const Eigen::Isometry3d W0 = sim.T_world_base.front();
  for (std::size_t k = 0; k < sim.raw.size(); ++k) {
    const Eigen::Matrix<double, 6, 1> xi = odometry3d::logSe3(delta) / dt;
    const auto motion = odometry3d::SweepMotion::constantVelocity(xi.head<3>(), xi.tail<3>());
    const double t_ref = odometry3d::sweepMidTime(sim.raw[k]);
    const odometry3d::Cloud3 c = odometry3d::preprocess(odometry3d::deskew(sim.raw[k], motion, t_ref), {});
    const auto r = odo.update(c, odo.predictConstantVelocity(c.stamp_s), odometry3d::Matrix6d::Zero());
    failed += r.converged ? 0 : 1;
    const Eigen::Isometry3d T = r.T_target_source * motion.at(t_ref).inverse();
    delta = prev.inverse() * T;
    if (!std::isnan(last)) dt = sim.raw[k].stamp_s - last;
    last = sim.raw[k].stamp_s;
    prev = T;
    se += (T.translation() - (W0.inverse() * sim.T_world_base[k]).translation()).squaredNorm();
  }
  return std::sqrt(se / double(sim.raw.size()));
}

}  // namespace

TEST(AggressiveLidarOnly, GuessSearchAfterTroubleHoldsTheRampThatTheDefaultsLose) {
  const test::CastSweeps sim =
      test::castScenarioSweeps(std::string(SLAMNAV_SOURCE_DIR) + "/scenarios/3d-aggressive.ini", 0, 70);  // 7 s: 2 s static, the 3 s ramp (pitch up to 3.1 deg), the first turn
  odometry3d::LidarOdometry3DParams defaults;
  odometry3d::LidarOdometry3DParams opt = defaults;
  opt.guess_search_when = "after_trouble";
  opt.guess_search.yaw_window_deg = 9;
  opt.guess_search.translation_window_m = 0.5;
  opt.guess_search.max_points = 150;
  opt.matcher.point_to_point_weight = 1.0;
  int failed_default = 0, failed_opt = 0;
  const double e_default = rmsError(sim, defaults, failed_default);
  const double e_opt = rmsError(sim, opt, failed_opt);
  std::cout << "aggressive 0..7 s lidar only: RMS position error defaults " << e_default << " m (" << failed_default
            << " failed), guess search after trouble + p2p 1: " << e_opt << " m (" << failed_opt << " failed)\n";
  // Measured (deterministic simulation): defaults 1.43 m with 10 failed sweeps (in the turn, after the
  // ramp left x lagging), the option 0.87 m with none. A gap, not a fix: GICP-class accuracy is not reached.
  EXPECT_GE(failed_default, 5);
  EXPECT_EQ(failed_opt, 0);
  EXPECT_GT(e_default, 1.0);
  EXPECT_LT(e_opt, 0.75 * e_default);
}
