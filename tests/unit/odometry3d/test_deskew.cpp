// Deskew undoes a known motion distortion: points sampled while the base moves
// (constant twist, or IMU-like pose samples) come back to where they were at the stamp.
#include <gtest/gtest.h>

#include "SyntheticScene3.h"
#include "slamnav/odometry3d/Deskew.h"
#include "slamnav/odometry3d/Registration3D.h"
#include "slamnav/odometry3d/VoxelFilter.h"

using namespace slamnav::odometry3d;
using namespace slamnav::odometry3d::test;

namespace {
/// The yard captured during a 0.1 s sweep ending at the stamp while the base
/// moves by `motion`: point i is seen at t_i from pose motion.at(t_i).
struct Distorted {
  Cloud3 cloud;           ///< what the sensor reports (each point in the base frame at its own time)
  Eigen::Matrix3Xf truth;  ///< the same points in the base frame at the stamp
};
Distorted capture(const SweepMotion& motion) {
  const Cloud3 at_stamp = observe(yard(0.3f), pose(0, 0, 1.8, 0, 0, 0), 40.f);
  Distorted d;
  d.truth = at_stamp.xyz;
  d.cloud = at_stamp;
  const auto n = at_stamp.size();
  d.cloud.time_s.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = -0.1 + 0.1 * double(i) / double(n);
    d.cloud.time_s[i] = float(t);
    d.cloud.xyz.col(Eigen::Index(i)) = (motion.at(t).inverse() * at_stamp.xyz.col(Eigen::Index(i)).cast<double>()).cast<float>();
  }
  return d;
}
double rmsError(const Eigen::Matrix3Xf& a, const Eigen::Matrix3Xf& b) {
  return std::sqrt(double((a - b).colwise().squaredNorm().mean()));
}
}  // namespace

TEST(Deskew, ConstantVelocityUndoesKnownDistortion) {
  // 10 m/s forward and 90 deg/s yaw: a fast car in a turn.
  const SweepMotion motion = SweepMotion::constantVelocity({10, 0.5, 0}, {0.02, 0, M_PI / 2});
  const Distorted d = capture(motion);
  const double before = rmsError(d.cloud.xyz, d.truth);
  const Cloud3 fixed = deskew(d.cloud, motion);
  const double after = rmsError(fixed.xyz, d.truth);
  EXPECT_GT(before, 0.3);
  EXPECT_LT(after, 1e-4);
  for (float t : fixed.time_s) EXPECT_EQ(t, 0.f);
}

TEST(Deskew, PoseSamplesLikeAnImuUndoKnownDistortion) {
  const SweepMotion truth = SweepMotion::constantVelocity({8, 0, 0}, {0, 0, 1.0});
  // An IMU at 200 Hz over the sweep: poses every 5 ms.
  std::vector<double> t;
  std::vector<Eigen::Isometry3d> T;
  for (int k = 0; k <= 20; ++k) {
    t.push_back(-0.1 + 0.005 * k);
    T.push_back(truth.at(t.back()));
  }
  const SweepMotion imu = SweepMotion::fromSamples(t, T);
  const Distorted d = capture(truth);
  const double before = rmsError(d.cloud.xyz, d.truth);
  const double after = rmsError(deskew(d.cloud, imu).xyz, d.truth);
  EXPECT_LT(after, 1e-4);
  EXPECT_LT(after, 0.001 * before);
}

TEST(Deskew, DeskewedSweepRegistersBetter) {
  // 10 m/s and 0.8 rad/s: the raw sweep is bent by up to 1 m and 4.6 deg. Registered to the scene at
  // the stamp (truth: the identity), the deskewed sweep lands on it; the raw one cannot.
  const SweepMotion motion = SweepMotion::constantVelocity({10, 0, 0}, {0, 0, 0.8});
  const Distorted d = capture(motion);
  const Target3D target(observe(yard(0.15f, 0.5f), pose(0, 0, 1.8, 0, 0, 0), 40.f).xyz, Target3DParams{});
  Matcher3DParams p;
  p.max_iterations = 50;
  const auto icp = makeRegistration3D(p);
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  AlignOptions wide;
  wide.max_correspondence_m = 1.0;
  const auto raw = icp->align(voxelDownsample(d.cloud, 0.4), target, I, wide);
  const auto fixed = icp->align(voxelDownsample(deskew(d.cloud, motion), 0.4), target, I, wide);
  const double raw_error = translationError(raw.T_target_source, I) + 0.1 * rotationErrorDeg(raw.T_target_source, I);
  EXPECT_TRUE(fixed.converged) << fixed.termination;
  EXPECT_LT(translationError(fixed.T_target_source, I), 0.01);
  EXPECT_LT(rotationErrorDeg(fixed.T_target_source, I), 0.05);
  // Raw: wrong pose, or rejected by the gates.
  EXPECT_TRUE(!raw.converged || raw_error > 0.05) << raw_error;
}

TEST(Deskew, TypedFailures) {
  Cloud3 c;
  c.xyz = Eigen::Matrix3Xf::Zero(3, 4);
  EXPECT_THROW(deskew(c, SweepMotion()), std::invalid_argument);  // no per-point time
  EXPECT_THROW(SweepMotion::fromSamples({0.0, 0.0}, {Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()}),
               std::invalid_argument);
  EXPECT_THROW(SweepMotion::fromSamples({0.0}, {}), std::invalid_argument);
}

TEST(Deskew, ExpLogRoundTrip) {
  Eigen::Matrix<double, 6, 1> xi;
  xi << 1.0, -2.0, 0.5, 0.3, -0.2, 1.1;
  const Eigen::Matrix<double, 6, 1> back = logSe3(expSe3(xi));
  EXPECT_LT((back - xi).norm(), 1e-9);
}

TEST(Deskew, TimesByAzimuthSpanOneSweep) {
  Cloud3 c;
  c.xyz.resize(3, 360);
  for (int i = 0; i < 360; ++i) {
    const double a = -(i * M_PI / 180.0);  // clockwise, like a Velodyne
    c.xyz.col(i) = Eigen::Vector3f(float(10 * std::cos(a)), float(10 * std::sin(a)), 0.f);
  }
  const Cloud3 t = assignTimesByAzimuth(c, 0.1, true);
  ASSERT_EQ(t.time_s.size(), 360u);
  EXPECT_NEAR(t.time_s.front(), -0.1, 1e-6);
  EXPECT_NEAR(t.time_s[180], -0.05, 1e-4);
  for (int i = 1; i < 360; ++i) EXPECT_GT(t.time_s[i], t.time_s[i - 1]);
}

TEST(Deskew, ToAReferenceTimeIsTheStampResultMovedThere) {
  const SweepMotion motion = SweepMotion::constantVelocity({8, 0.5, 0}, {0.02, 0, 1.2});
  const Distorted d = capture(motion);
  Cloud3 c = d.cloud;
  c.stamp_s = 100.0;
  const double tm = sweepMidTime(c);
  EXPECT_NEAR(tm, -0.05, 1e-3);  // times in [-0.1, 0)
  const Cloud3 at_stamp = deskew(c, motion);
  const Cloud3 at_mid = deskew(c, motion, tm);
  EXPECT_DOUBLE_EQ(at_mid.stamp_s, 100.0 + tm);
  EXPECT_EQ(at_mid.time_s.size(), c.size());
  EXPECT_EQ(*std::max_element(at_mid.time_s.begin(), at_mid.time_s.end()), 0.0f);
  // p_mid = T_ref_base(tm)^-1 p_stamp, within the 0.5 ms pose grid's first-order interpolation.
  const Cloud3 expected = transformCloud(at_stamp, motion.at(tm).inverse());
  EXPECT_LT(rmsError(at_mid.xyz, expected.xyz), 1e-4);
  EXPECT_LT(rmsError(at_stamp.xyz, d.truth), 1e-4);
}
