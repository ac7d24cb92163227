// Real data: MRPT's VLP-16 rawlog holds one real sweep (11k points). Its two
// interleaved halves (alternate firings) sample the same real surfaces
// differently; one half moved by a known transform must be registered back by
// NDT and by point-to-plane ICP, and the two must agree.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "SyntheticScene3.h"
#include "VelodyneLog.h"
#include "slamnav/io/Vlp16Decoder.h"
#include "slamnav/odometry3d/Preprocess3D.h"
#include "slamnav/odometry3d/Registration3D.h"

using namespace slamnav::odometry3d;
using namespace slamnav::odometry3d::test;

TEST(RealVelodyne, InterleavedHalvesOfARealSweepRegisterAndMatchersAgree) {
  const auto sweeps = readVelodyneSweeps(std::string(SLAMNAV_MRPT_DATASETS) + "/test_velodyne_VLP16.rawlog");
  ASSERT_EQ(sweeps.size(), 1u);
  const Cloud3& sweep = sweeps[0].cloud;
  ASSERT_GT(sweep.size(), 10000u);
  ASSERT_EQ(sweep.time_s.size(), sweep.size());
  // MRPT's firing-time model: one revolution (~0.1 s at 600 rpm) of per-point times.
  const auto [tmin, tmax] = std::minmax_element(sweep.time_s.begin(), sweep.time_s.end());
  EXPECT_GT(*tmax - *tmin, 0.05f);
  EXPECT_LT(*tmax - *tmin, 0.15f);

  Preprocess3DParams pre;
  pre.min_range_m = 0.5;
  pre.voxel = "fixed";
  pre.voxel_m = 0.2;  // a small indoor-ish scene: keep structure
  const Cloud3 a = preprocess(selectPoints(sweep, slamnav::io::vlp16FiringHalf(sweep.ring, 0)), pre);
  const Cloud3 b = selectPoints(sweep, slamnav::io::vlp16FiringHalf(sweep.ring, 1));
  const Eigen::Isometry3d T_true = pose(0.15, -0.1, 0.03, 0.5, -0.5, 2.0);
  const Cloud3 source = preprocess(transformCloud(b, T_true.inverse()), pre);
  Target3DParams tp;
  tp.voxel_m = 0.5;
  const Target3D target(selectPoints(sweep, slamnav::io::vlp16FiringHalf(sweep.ring, 0)).xyz, tp);
  std::cout << "real sweep: " << sweep.size() << " points; source " << source.size() << ", target half "
            << a.size() << " (after a 0.2 m voxel)\n";
  Matcher3DParams np, ip;
  np.method = "ndt";
  ip.method = "icp";
  np.ndt_max_iterations = 50;
  const auto rn = makeRegistration3D(np)->align(source, target, Eigen::Isometry3d::Identity());
  const auto ri = makeRegistration3D(ip)->align(source, target, Eigen::Isometry3d::Identity());
  for (const auto* r : {&rn, &ri}) {
    std::cout << "  " << r->termination << " error " << translationError(r->T_target_source, T_true) << " m, "
              << rotationErrorDeg(r->T_target_source, T_true) << " deg, fitness " << r->fitness_m << " overlap "
              << r->overlap << "\n";
    EXPECT_TRUE(r->converged) << r->termination;
    EXPECT_LT(translationError(r->T_target_source, T_true), 0.03);
    EXPECT_LT(rotationErrorDeg(r->T_target_source, T_true), 0.5);
    EXPECT_GT(r->overlap, 0.8);
  }
  EXPECT_LT(translationError(rn.T_target_source, ri.T_target_source), 0.03);
  EXPECT_LT(rotationErrorDeg(rn.T_target_source, ri.T_target_source), 0.5);
}
