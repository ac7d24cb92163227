// The SE(3) keyframe graph of the 3D pipeline (LIO-SAM shape): one pose per
// keyframe in the map frame (z up, gravity -z), lidar odometry edges between
// consecutive keyframes, optional IMU preintegration factors with a velocity
// and a bias variable per keyframe (bias random walk between them), GNSS
// position factors with lever arm and loop closures, each role with its own
// robust kernel; solved incrementally (backend::IncrementalOptimizer) after
// every keyframe and once in batch (Levenberg-Marquardt) at the end.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <vector>

#include "slamnav/backend/IncrementalOptimizer.h"
#include "slamnav/backend/Optimizer.h"
#include "slamnav/imu/ImuParams.h"
#include "slamnav/imu/PreintegratedImu.h"

namespace slamnav::slam3d {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

struct KeyframeGraph3DParams {
  backend::IncrementalParams incremental;
  bool imu_factors = false;
  imu::ImuNoiseParams noise;
  double gravity_mps2 = 9.80665;
  double velocity_prior_sigma_mps = 2.0;   ///< weak prior on every keyframe velocity (keeps gaps regular)
  double first_velocity_sigma_mps = 0.1;   ///< static start
  double gyro_bias_sigma_radps = 1e-3;     ///< prior on the first bias (around the static estimate)
  double accel_bias_sigma_mps2 = 0.1;
  /// With IMU factors the first pose is not fixed: a prior holds its translation and yaw (the
  /// gauge) and leaves roll / pitch (the static initialisation's gravity direction, tilted by the
  /// accelerometer bias it cannot separate) this loose, for gravity and the bias to settle.
  double first_tilt_sigma_rad = 0.02;
};

struct GraphCounts {
  std::size_t keyframes = 0, odometry = 0, imu = 0, gnss = 0, loops = 0, wheel = 0;
};

class KeyframeGraph3D {
 public:
  explicit KeyframeGraph3D(const KeyframeGraph3DParams& p);
  ~KeyframeGraph3D();

  /// The first keyframe is anchored at T_map_base (with the first bias
  /// `bias0` and velocity prior when IMU factors are on); later ones are tied
  /// to the previous keyframe by the odometry edge T_prev_this with
  /// `information` (tangent (translation, rotation)) and, when given, the
  /// preintegrated IMU over the interval. Returns the keyframe index.
  std::size_t addKeyframe(double stamp_s, const Eigen::Isometry3d& T_map_base_guess,
                          const Eigen::Isometry3d& T_prev_this, const Matrix6d& information,
                          const std::optional<imu::PreintegratedImu>& imu, const Eigen::Vector3d& v_map_guess,
                          const imu::ImuBias& bias0 = {});
  void addGnss(std::size_t k, const Eigen::Vector3d& p_map_antenna, const Eigen::Matrix3d& information,
               const Eigen::Vector3d& lever_base, std::shared_ptr<const backend::RobustKernel> kernel);
  void addLoop(std::size_t i, std::size_t j, const Eigen::Isometry3d& T_i_j, const Matrix6d& information,
               std::shared_ptr<const backend::RobustKernel> kernel);
  /// Wheel odometry between keyframes i and j: the planar translation t_i_j (x forward, y left in
  /// the base frame at i) with its 2x2 information; z and the rotation are left free.
  void addPlanarOdometry(std::size_t i, std::size_t j, const Eigen::Vector2d& t_i_j,
                         const Eigen::Matrix2d& information);

  /// Where the IMU sits in the base frame (its samples rotated into base axes); used by the IMU
  /// factors added after this call (velocity variables are the IMU point's velocity).
  void setImuLever(const Eigen::Vector3d& lever_base_imu) { imu_lever_ = lever_base_imu; }

  backend::UpdateResult update();
  /// Batch solve of the whole graph from the current estimate; later pose() calls read its result.
  backend::OptimizeResult finalSolve(const backend::OptimizerParams& p);

  std::size_t size() const { return stamps_.size(); }
  double stamp(std::size_t k) const { return stamps_[k]; }
  Eigen::Isometry3d pose(std::size_t k) const;
  Eigen::Vector3d velocity(std::size_t k) const;  ///< zero without IMU factors
  imu::ImuBias bias(std::size_t k) const;          ///< zero without IMU factors
  /// 6x6 marginal covariance of pose k (tangent (translation, rotation)); nullopt if singular.
  std::optional<Matrix6d> marginal(std::size_t k);
  const backend::PoseGraph& graph() const;
  const GraphCounts& counts() const { return counts_; }

 private:
  const backend::Variable& value(backend::Key key) const;

  KeyframeGraph3DParams p_;
  backend::IncrementalOptimizer opt_;
  std::vector<double> stamps_;
  std::optional<backend::PoseGraph> final_;  ///< after finalSolve
  GraphCounts counts_;
  Eigen::Vector3d imu_lever_ = Eigen::Vector3d::Zero();
};

/// Keys: pose k = Key(k), velocity = Key(k, 'v'), bias = Key(k, 'b').
backend::Key poseKey(std::size_t k);
backend::Key velocityKey(std::size_t k);
backend::Key biasKey(std::size_t k);

}  // namespace slamnav::slam3d
