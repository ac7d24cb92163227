// Degeneracy reported by the 3D lidar odometry on the simulator's own sweeps
// (scenarios/3d-corridor.ini and 3d-parking.ini, cast, decoded by libs/io,
// deskewed with the true motion): in the corridor the registration flags the
// translation along the corridor axis (within a few degrees), keeps the
// prediction along it, corrects the rest, and `information_observable` carries
// no information along it; in the parking lot nothing is flagged.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "CastSweeps.h"
#include "slamnav/odometry3d/Deskew.h"
#include "slamnav/odometry3d/LidarOdometry3D.h"
#include "slamnav/odometry3d/Preprocess3D.h"

using namespace slamnav;
using namespace slamnav::sim3d;

namespace {

struct SimRun {
  std::vector<odometry3d::Cloud3> clouds;   ///< base frame, deskewed to the stamp with the true motion
  std::vector<Eigen::Isometry3d> T_world_base;  ///< truth at each stamp
};

SimRun simulateSweeps(const std::string& scenario, std::size_t first, std::size_t count) {
  const test::CastSweeps cast =
      test::castScenarioSweeps(std::string(SLAMNAV_SOURCE_DIR) + "/scenarios/" + scenario, first, count);
  SimRun run;
  for (std::size_t k = 0; k < cast.raw.size(); ++k) {
    const double stamp = cast.raw[k].stamp_s;
    const Eigen::Isometry3d& T0 = cast.T_world_base[k];
    std::vector<double> t;
    std::vector<Eigen::Isometry3d> T;
    for (int i = -1; i <= 22; ++i) t.push_back(0.005 * i), T.push_back(T0.inverse() * cast.traj.pose(stamp + 0.005 * i));
    run.clouds.push_back(odometry3d::preprocess(odometry3d::deskew(cast.raw[k], odometry3d::SweepMotion::fromSamples(t, T)), {}));
    run.T_world_base.push_back(T0);
  }
  return run;
}

struct Flags {
  int sweeps = 0, degenerate = 0, along_axis = 0;
  std::string supports;  ///< localizability of the flagged sweeps (for the failure message)
  double worst_kept_error_m = 0, worst_corrected_error_m = 0, worst_observable_info = 0, info_across = 0;
};

/// Lidar-only odometry from the true poses offset by `offset_base` (in the base frame): the
/// prediction is off by a known amount, the flag and the kept / corrected offset are measured.
/// zero_motion: the prediction is the previous sweep's true pose (a guess that does not move).
Flags run(const SimRun& sim, const Eigen::Vector3d& axis_world, const Eigen::Vector3d& offset_base,
          bool zero_motion = false, std::size_t score_from = 2) {
  odometry3d::LidarOdometry3DParams p;
  odometry3d::LidarOdometry3D odo(p);
  Flags f;
  const Eigen::Isometry3d W0 = sim.T_world_base.front();
  for (std::size_t k = 0; k < sim.clouds.size(); ++k) {
    const Eigen::Isometry3d truth = W0.inverse() * sim.T_world_base[k];
    Eigen::Isometry3d predicted = truth;
    if (k > 0) predicted.translation() += truth.rotation() * offset_base;
    if (k > 0 && zero_motion) predicted = W0.inverse() * sim.T_world_base[k - 1];
    const auto r = odo.update(sim.clouds[k], predicted, odometry3d::Matrix6d::Zero());
    // Scored from the third sweep: a map of one sweep is mostly single ring lines, which have no
    // plane (no normal), so the second sweep sees few planes anywhere.
    if (k < score_from) continue;
    ++f.sweeps;
    if (!r.degenerate) continue;
    ++f.degenerate;
    std::ostringstream o;
    o << " [" << k << ": " << r.localizability.transpose() << "]";
    f.supports += o.str();
    // The first degenerate direction: translation only, along the corridor (base frame).
    const Eigen::Vector3d t = r.degenerate_basis.col(0).head<3>();
    const Eigen::Vector3d axis_base = (W0.rotation() * truth.rotation()).transpose() * axis_world;
    const double angle = std::acos(std::min(1.0, std::abs(t.normalized().dot(axis_base))));
    if (r.degenerate_basis.col(0).tail<3>().norm() < 1e-9 && angle < 5 * M_PI / 180) ++f.along_axis;
    // Along the axis the prediction is kept, across it the scan corrects it.
    const Eigen::Vector3d err_base = truth.rotation().transpose() * (r.T_target_source.translation() - truth.translation());
    if (zero_motion) continue;  // nothing is kept exactly: the guess itself lags
    f.worst_kept_error_m = std::max(f.worst_kept_error_m, std::abs(err_base.dot(axis_base) - offset_base.dot(axis_base)));
    f.worst_corrected_error_m = std::max(f.worst_corrected_error_m, (err_base - axis_base * err_base.dot(axis_base)).norm());
    Eigen::Matrix<double, 6, 1> v = Eigen::Matrix<double, 6, 1>::Zero();
    v.head<3>() = axis_base;
    f.worst_observable_info = std::max(f.worst_observable_info, v.dot(r.information_observable * v));
    Eigen::Matrix<double, 6, 1> across = Eigen::Matrix<double, 6, 1>::Zero();
    across(2) = 1;  // the floor constrains z
    f.info_across = std::max(f.info_across, across.dot(r.information_observable * across));
  }
  return f;
}

}  // namespace

TEST(DegeneracyOnSimulatedSweeps, CorridorFlagsItsAxisAndKeepsThePredictionAlongIt) {
  // 3d-corridor: 2 s static, 3 s ramp to 2 m/s along +x between walls 6.5 m apart.
  const SimRun sim = simulateSweeps("3d-corridor.ini", 60, 12);
  // The prediction is 8 cm ahead along the corridor and 6 cm to the side.
  const Flags f = run(sim, Eigen::Vector3d::UnitX(), Eigen::Vector3d(0.08, 0.06, 0.0));
  ASSERT_EQ(f.sweeps, 10);
  EXPECT_GE(f.degenerate, 9) << "of " << f.sweeps;
  EXPECT_EQ(f.along_axis, f.degenerate);
  EXPECT_LT(f.worst_kept_error_m, 0.01);       // along the axis: the prediction, exactly
  EXPECT_LT(f.worst_corrected_error_m, 0.03);  // across: the 6 cm offset removed by the walls
  EXPECT_LT(f.worst_observable_info, 1e-3 * f.info_across);  // the flagged axis is within ~2 deg of x
  EXPECT_GT(f.info_across, 1e4);
}

TEST(DegeneracyOnSimulatedSweeps, CorridorIsFlaggedAlongItsAxisWhenTheGuessDoesNotMove) {
  // Cruising at 2 m/s (20 cm per sweep) with a guess that stays at the previous pose: the flag
  // must come from the geometry of the pairs, not from the guess being off along the axis.
  const SimRun sim = simulateSweeps("3d-corridor.ini", 60, 12);
  const Flags f = run(sim, Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero(), true);
  ASSERT_EQ(f.sweeps, 10);
  EXPECT_GE(f.degenerate, 9) << "of " << f.sweeps << f.supports;
  EXPECT_EQ(f.along_axis, f.degenerate);
}

TEST(DegeneracyOnSimulatedSweeps, CorridorRampIsFlaggedFromItsFirstMetres) {
  // The acceleration ramp (2 s static, then 3 s to 2 m/s): the map from 10 static sweeps, scored
  // on sweeps 20..33 (the first ~1.3 m), guess at the previous pose.
  const SimRun sim = simulateSweeps("3d-corridor.ini", 10, 24);
  const Flags f = run(sim, Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero(), true, 10);
  ASSERT_EQ(f.sweeps, 14);
  EXPECT_GE(f.degenerate, 13) << "of " << f.sweeps << f.supports;
  EXPECT_EQ(f.along_axis, f.degenerate);
}

TEST(DegeneracyOnSimulatedSweeps, ParkingIsNotDegenerate) {
  const SimRun sim = simulateSweeps("3d-parking.ini", 60, 8);
  const Flags f = run(sim, Eigen::Vector3d::UnitX(), Eigen::Vector3d(0.08, 0.06, 0.0));
  ASSERT_EQ(f.sweeps, 6);
  EXPECT_EQ(f.degenerate, 0) << f.supports;
}
