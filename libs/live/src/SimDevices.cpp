#include "SimDevices.h"

#include <mrpt/core/Clock.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "slamnav/live/SensorThread.h"
#include "slamnav/live/SimBase.h"

namespace slamnav::live {

IMPLEMENTS_GENERIC_SENSOR(CSlamnavSimLidar, slamnav::live)
IMPLEMENTS_GENERIC_SENSOR(CSlamnavSimOdometry, slamnav::live)

namespace {

/// `path` relative to the INI's folder (DeviceConfig passes it as slamnav_ini_dir).
std::string resolve(const mrpt::config::CConfigFileBase& cfg, const std::string& section, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return path;
  const std::string dir = cfg.read_string(section, "slamnav_ini_dir", "");
  return dir.empty() ? path : (std::filesystem::path(dir) / p).lexically_normal().string();
}

std::shared_ptr<SimBase> baseNamed(const std::string& name) {
  auto b = findSimBase(name);
  if (!b) throw std::runtime_error("no simulated base '" + name + "' to ride on (set [base] type = sim)");
  return b;
}

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

double readSilentAfter(const mrpt::config::CConfigFileBase& cfg, const std::string& section) {
  const double s = cfg.read_double(section, "fault_silent_after_s", 0);
  if (s < 0) throw std::invalid_argument("fault_silent_after_s must be >= 0");
  return s;
}

}  // namespace

void CSlamnavSimLidar::loadConfig_sensorSpecific(const mrpt::config::CConfigFileBase& cfg, const std::string& section) {
  const std::string world = cfg.read_string(section, "world", "", true);
  world_ = std::make_shared<sim::WorldMap>(sim::WorldMap::load(resolve(cfg, section, world)));
  base_name_ = cfg.read_string(section, "base", "base");
  params_.beams = cfg.read_int(section, "beams", params_.beams);
  params_.fov_deg = cfg.read_double(section, "fov_deg", params_.fov_deg);
  params_.max_range_m = cfg.read_double(section, "max_range_m", params_.max_range_m);
  params_.range_noise_std_m = cfg.read_double(section, "range_noise_std_m", params_.range_noise_std_m);
  params_.mount_x_m = cfg.read_double(section, "mount_x_m", params_.mount_x_m);
  params_.mount_z_m = cfg.read_double(section, "mount_z_m", params_.mount_z_m);
  params_.seed = static_cast<std::uint32_t>(cfg.read_int(section, "seed", static_cast<int>(params_.seed)));
  if (params_.beams < 2 || params_.beams > 10000) throw std::invalid_argument("beams must be in [2, 10000]");
  if (!(params_.fov_deg > 0 && params_.fov_deg <= 360)) throw std::invalid_argument("fov_deg must be in (0, 360]");
  if (!(params_.max_range_m > 0)) throw std::invalid_argument("max_range_m must be > 0");
  if (params_.range_noise_std_m < 0) throw std::invalid_argument("range_noise_std_m must be >= 0");
  silent_after_s_ = readSilentAfter(cfg, section);
}

void CSlamnavSimLidar::initialize() {
  base_ = baseNamed(base_name_);
  if (!lidar_) lidar_ = std::make_unique<sim::Lidar>(params_), start_ = std::chrono::steady_clock::now();
  m_state = ssWorking;
}

void CSlamnavSimLidar::doProcess() {
  if (!base_ || !lidar_) throw std::runtime_error("simulated lidar not initialized");
  if (silent_after_s_ > 0 && secondsSince(start_) > silent_after_s_) return;  // injected: the lidar went quiet
  const SimBase::Truth truth = base_->truthAt(hostNow());
  auto scan = lidar_->scan(*world_, truth.T_world_base, {}, mrpt::Clock::nowDouble());
  scan->sensorLabel = m_sensorLabel;
  appendObservation(scan);
}

void CSlamnavSimOdometry::loadConfig_sensorSpecific(const mrpt::config::CConfigFileBase& cfg,
                                                   const std::string& section) {
  base_name_ = cfg.read_string(section, "base", "base");
  xy_std_per_m_ = cfg.read_double(section, "xy_std_per_m", xy_std_per_m_);
  yaw_std_deg_per_m_ = cfg.read_double(section, "yaw_std_deg_per_m", yaw_std_deg_per_m_);
  yaw_std_per_rad_ = cfg.read_double(section, "yaw_std_per_rad", yaw_std_per_rad_);
  seed_ = static_cast<std::uint32_t>(cfg.read_int(section, "seed", static_cast<int>(seed_)));
  if (xy_std_per_m_ < 0 || yaw_std_deg_per_m_ < 0 || yaw_std_per_rad_ < 0)
    throw std::invalid_argument("odometry noise stds must be >= 0");
  silent_after_s_ = readSilentAfter(cfg, section);
}

void CSlamnavSimOdometry::initialize() {
  base_ = baseNamed(base_name_);
  if (!have_last_) rng_.seed(seed_), start_ = std::chrono::steady_clock::now();
  m_state = ssWorking;
}

void CSlamnavSimOdometry::doProcess() {
  if (!base_) throw std::runtime_error("simulated odometry not initialized");
  if (silent_after_s_ > 0 && secondsSince(start_) > silent_after_s_) return;
  const SimBase::Truth truth = base_->truthAt(hostNow());
  if (!have_last_) {
    have_last_ = true;
    T_world_last_ = truth.T_world_base;
    T_odom_ = truth.T_world_base;  // the odometry frame starts at the true pose, then drifts
  }
  const common::Pose2 d = common::between(T_world_last_, truth.T_world_base);
  T_world_last_ = truth.T_world_base;
  const double dist = std::hypot(d.x, d.y);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double xy_std = xy_std_per_m_ * dist;
  const double yaw_std = yaw_std_deg_per_m_ * M_PI / 180 * dist + yaw_std_per_rad_ * std::abs(d.yaw);
  const common::Pose2 noisy(d.x + xy_std * n01(rng_), d.y + xy_std * n01(rng_), d.yaw + yaw_std * n01(rng_));
  T_odom_ = T_odom_ * noisy;
  auto o = std::make_shared<mrpt::obs::CObservationOdometry>();
  o->sensorLabel = m_sensorLabel;
  o->timestamp = mrpt::Clock::now();
  o->odometry = mrpt::poses::CPose2D(T_odom_.x, T_odom_.y, T_odom_.yaw);
  o->hasVelocities = true;
  o->velocityLocal = mrpt::math::TTwist2D(truth.v_mps, 0, truth.w_radps);
  appendObservation(o);
}

}  // namespace slamnav::live
