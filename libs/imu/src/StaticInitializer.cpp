#include "slamnav/imu/StaticInitializer.h"

#include <Eigen/Geometry>
#include <cmath>

namespace slamnav::imu {

std::string toString(StaticInitStatus s) {
  switch (s) {
    case StaticInitStatus::Ok: return "ok";
    case StaticInitStatus::TooShort: return "too short";
    case StaticInitStatus::Moving: return "moving";
    case StaticInitStatus::BiasNotConverged: return "bias not converged";
    case StaticInitStatus::BadGravity: return "bad gravity";
  }
  return "?";
}

namespace {

struct Moments {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d std = Eigen::Vector3d::Zero();  // sample std per axis
};

template <class Get>
Moments moments(const std::vector<ImuSample>& samples, Get get) {
  Moments m;
  for (const auto& s : samples) m.mean += get(s);
  m.mean /= static_cast<double>(samples.size());
  for (const auto& s : samples) m.std += (get(s) - m.mean).cwiseAbs2();
  m.std = (m.std / static_cast<double>(samples.size() - 1)).cwiseSqrt();
  return m;
}

}  // namespace

StaticInitResult initializeStatic(const std::vector<ImuSample>& samples, const StaticInitParams& params,
                                  double gravity_mps2) {
  StaticInitResult r;
  if (samples.size() < 2) return r;
  r.duration_s = samples.back().stamp_s - samples.front().stamp_s;
  if (r.duration_s < params.min_duration_s) return r;

  // 1. Gyro bias: the mean rate, and how well the mean is known.
  const Moments gyro = moments(samples, [](const ImuSample& s) { return s.gyro_radps; });
  r.gyro_bias_radps = gyro.mean;
  r.gyro_mean_std_radps = gyro.std / std::sqrt(static_cast<double>(samples.size()));

  // 2. Gravity direction: at rest the specific force is R_w_b^T (0, 0, +g).
  const Moments accel = moments(samples, [](const ImuSample& s) { return s.accel_mps2; });
  const Eigen::Vector3d f = accel.mean;
  r.accel_norm_mps2 = f.norm();
  r.roll_rad = std::atan2(f.y(), f.z());
  r.pitch_rad = std::atan2(-f.x(), std::hypot(f.y(), f.z()));
  r.R_w_b = (Eigen::AngleAxisd(r.pitch_rad, Eigen::Vector3d::UnitY()) *
             Eigen::AngleAxisd(r.roll_rad, Eigen::Vector3d::UnitX()))
                .toRotationMatrix();

  // 3. Status, most fundamental first.
  if (gyro.std.maxCoeff() > params.max_gyro_std_radps) r.status = StaticInitStatus::Moving;
  else if (std::abs(r.accel_norm_mps2 - gravity_mps2) > params.max_accel_norm_error_mps2)
    r.status = StaticInitStatus::BadGravity;
  else if (r.gyro_mean_std_radps.maxCoeff() > params.max_gyro_mean_std_radps)
    r.status = StaticInitStatus::BiasNotConverged;
  else
    r.status = StaticInitStatus::Ok;
  return r;
}

}  // namespace slamnav::imu
