// The ground-truth motion of the vehicle base: a Path driven with a smooth
// speed profile (rest, cosine ramp up, cruise, cosine ramp down, rest), yaw
// along the path, and body roll/pitch proportional to the lateral and
// longitudinal accelerations (suspension), so the motion is truly 3D.
// Velocities and accelerations are derivatives of pose(t) itself, so simulated
// IMU readings are consistent with the ground truth to numerical precision.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "slamnav/config/Field.h"
#include "slamnav/sim3d/Path.h"

namespace slamnav::sim3d {

/// The [trajectory] section.
struct TrajectoryParams {
  std::vector<double> start = {0, 0, 0};  ///< x_m y_m yaw_deg
  std::string segments = "straight 50";
  double cruise_speed_mps = 5;
  double ramp_time_s = 3;
  double static_start_s = 2;
  double static_end_s = 1;
  double transition_length_m = 3;
  double roll_per_lateral_accel_deg = 0.5;      ///< deg per m/s^2 (outward roll in turns)
  double pitch_per_longitudinal_accel_deg = 0.4;  ///< deg per m/s^2 (nose dips when braking)
  double base_height_m = 0;  ///< z of the base frame above the world origin

  template <class V>
  void visit(V& v) {
    v.field("start", start, "start pose on the ground: x_m y_m yaw_deg");
    v.field("segments", segments,
            "path as 'straight L_M; left ANGLE_DEG RADIUS_M; right ANGLE_DEG RADIUS_M; ...' (';' separated)");
    v.field("cruise_speed_mps", cruise_speed_mps, "speed between the ramps", config::positive());
    v.field("ramp_time_s", ramp_time_s, "duration of the cosine speed ramps (start and end)", config::positive());
    v.field("static_start_s", static_start_s, "rest before moving (IMU initialisation)", config::nonNegative());
    v.field("static_end_s", static_end_s, "rest after stopping", config::nonNegative());
    v.field("transition_length_m", transition_length_m, "clothoid length into and out of every turn",
            config::nonNegative());
    v.field("roll_per_lateral_accel_deg", roll_per_lateral_accel_deg, "body roll per m/s^2 of lateral acceleration",
            config::between(0, 5));
    v.field("pitch_per_longitudinal_accel_deg", pitch_per_longitudinal_accel_deg,
            "body pitch per m/s^2 of longitudinal acceleration", config::between(0, 5));
    v.field("base_height_m", base_height_m, "height of the base frame above the world z = 0");
  }
  void validate() const;
};

/// Full kinematic state of a frame at one instant.
struct Kinematics {
  double t_s = 0;
  Eigen::Isometry3d T_world_frame = Eigen::Isometry3d::Identity();
  Eigen::Vector3d v_world_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_world_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_frame_radps = Eigen::Vector3d::Zero();  ///< angular rate in the frame itself
};

class Trajectory {
 public:
  /// Throws std::invalid_argument when the segments are malformed or the path
  /// is shorter than the two speed ramps.
  explicit Trajectory(const TrajectoryParams& p);

  double duration() const { return duration_; }
  double length() const { return path_.length(); }
  /// Pose of the base at time t (seconds since the start), clamped to [0, duration].
  Eigen::Isometry3d pose(double t) const;
  /// Pose of a frame rigidly attached to the base (T_base_frame) with its derivatives.
  Kinematics kinematics(double t, const Eigen::Isometry3d& T_base_frame = Eigen::Isometry3d::Identity()) const;
  /// Forward speed and yaw rate of the base (for wheel odometry).
  double speed(double t) const;
  /// Points of the driven path every step_m (for keeping clutter off the road).
  std::vector<Eigen::Vector2d> pathSamples(double step_m) const;
  double yawRate(double t) const;

 private:
  struct Motion {
    double s, v, a;
  };
  Motion motion(double t) const;

  TrajectoryParams p_;
  Path path_;
  double t_cruise_ = 0, t_brake_ = 0, t_stop_ = 0, duration_ = 0;
};

/// x y z roll pitch yaw (m, deg) -> pose; 3 values: translation only.
Eigen::Isometry3d poseFromVector(const std::vector<double>& v);

}  // namespace slamnav::sim3d
