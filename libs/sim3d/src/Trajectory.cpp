#include "slamnav/sim3d/Trajectory.h"

#include <cmath>
#include <stdexcept>

namespace slamnav::sim3d {

namespace {
constexpr double kDeg = M_PI / 180.0;

Path makePath(const TrajectoryParams& p) {
  return Path(parseSegments(p.segments, p.transition_length_m), {p.start[0], p.start[1]}, p.start[2] * kDeg);
}

// log(R) as a rotation vector.
Eigen::Vector3d logSO3(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}
}  // namespace

void TrajectoryParams::validate() const {
  if (start.size() != 3) throw config::InvalidParam("start", "needs x_m y_m yaw_deg");
  try {
    parseSegments(segments, transition_length_m);
  } catch (const std::invalid_argument& e) {
    throw config::InvalidParam("segments", e.what());
  }
  double length = 0;
  for (const auto& piece : parseSegments(segments, transition_length_m)) length += piece.length_m;
  if (length < cruise_speed_mps * ramp_time_s)
    throw config::InvalidParam("segments", "path of " + std::to_string(length) +
                                               " m is shorter than the two speed ramps (cruise_speed_mps * ramp_time_s = " +
                                               std::to_string(cruise_speed_mps * ramp_time_s) + " m)");
}

Trajectory::Trajectory(const TrajectoryParams& p) : p_(p), path_(makePath(p)) {
  const double ramp_len = 0.5 * p.cruise_speed_mps * p.ramp_time_s;  // each ramp
  if (path_.length() < 2 * ramp_len) throw std::invalid_argument("path shorter than the speed ramps");
  t_cruise_ = p.static_start_s + p.ramp_time_s;
  t_brake_ = t_cruise_ + (path_.length() - 2 * ramp_len) / p.cruise_speed_mps;
  t_stop_ = t_brake_ + p.ramp_time_s;
  duration_ = t_stop_ + p.static_end_s;
}

// s(t), v(t), a(t). On a ramp of duration T (u = tau / T) the acceleration is
// (2/3)(vc/T)(1 - cos 2 pi u)^2: zero with zero jerk and snap at both ends, so
// the pitch that follows the acceleration has a continuous rate and angular
// acceleration, and the IMU's lever-arm acceleration has no jumps.
Trajectory::Motion Trajectory::motion(double t) const {
  const double vc = p_.cruise_speed_mps, T = p_.ramp_time_s, t0 = p_.static_start_s;
  const double ramp_len = 0.5 * vc * T;
  auto ramp = [&](double tau) {  // distance, speed, acceleration of the ramp up at tau in [0, T]
    const double u = tau / T, c = 2 * M_PI, pi2 = M_PI * M_PI;
    const double om = 1 - std::cos(c * u);
    return Motion{vc * T * (0.5 * u * u + (std::cos(c * u) - 1) / (3 * pi2) - (std::cos(2 * c * u) - 1) / (48 * pi2)),
                  vc * (u - 2 * std::sin(c * u) / (3 * M_PI) + std::sin(2 * c * u) / (12 * M_PI)),
                  2.0 / 3.0 * vc / T * om * om};
  };
  if (t <= t0) return {0, 0, 0};
  if (t < t_cruise_) return ramp(t - t0);
  if (t < t_brake_) return {ramp_len + vc * (t - t_cruise_), vc, 0};
  if (t < t_stop_) {  // the ramp up played backwards
    const Motion m = ramp(t_stop_ - t);
    return {path_.length() - m.s, m.v, -m.a};
  }
  return {path_.length(), 0, 0};
}

Eigen::Isometry3d Trajectory::pose(double t) const {
  const Motion m = motion(t);
  const PathPoint pp = path_.at(m.s);
  const double a_lat = pp.curvature_1pm * m.v * m.v;
  const double roll = p_.roll_per_lateral_accel_deg * kDeg * a_lat;
  const double pitch = -p_.pitch_per_longitudinal_accel_deg * kDeg * m.a;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(pp.heading_rad, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(pp.xy_m.x(), pp.xy_m.y(), p_.base_height_m);
  return T;
}

Kinematics Trajectory::kinematics(double t, const Eigen::Isometry3d& T_base_frame) const {
  // Fourth-order central differences of the pose itself; positions relative to
  // the pose at t to keep round-off far below the noise of any real IMU.
  constexpr double h = 2e-3;
  Eigen::Isometry3d T[5];
  for (int i = 0; i < 5; ++i) T[i] = pose(t + (i - 2) * h) * T_base_frame;
  const Eigen::Vector3d p0 = T[2].translation();
  Eigen::Vector3d d[5];
  for (int i = 0; i < 5; ++i) d[i] = T[i].translation() - p0;
  Kinematics k;
  k.t_s = t;
  k.T_world_frame = T[2];
  k.v_world_mps = (d[0] - 8 * d[1] + 8 * d[3] - d[4]) / (12 * h);
  k.a_world_mps2 = (-d[0] + 16 * d[1] + 16 * d[3] - d[4]) / (12 * h * h);  // d[2] = 0
  const Eigen::Matrix3d Rt = T[2].linear().transpose();
  Eigen::Vector3d w[5];
  for (int i = 0; i < 5; ++i) w[i] = logSO3(Rt * T[i].linear());  // rotation relative to t, in the frame
  k.omega_frame_radps = (w[0] - 8 * w[1] + 8 * w[3] - w[4]) / (12 * h);
  return k;
}

double Trajectory::speed(double t) const { return motion(t).v; }

std::vector<Eigen::Vector2d> Trajectory::pathSamples(double step_m) const {
  std::vector<Eigen::Vector2d> out;
  for (double s = 0; s < path_.length() + step_m; s += step_m) out.push_back(path_.at(s).xy_m);
  return out;
}

double Trajectory::yawRate(double t) const {
  const Motion m = motion(t);
  return path_.at(m.s).curvature_1pm * m.v;
}

Eigen::Isometry3d poseFromVector(const std::vector<double>& v) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(v.at(0), v.at(1), v.at(2));
  if (v.size() >= 6)
    T.linear() = (Eigen::AngleAxisd(v[5] * kDeg, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(v[4] * kDeg, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(v[3] * kDeg, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
  return T;
}

}  // namespace slamnav::sim3d
