#include "slamnav/live/SimBase.h"

#include <map>

namespace slamnav::live {

namespace {
sim::OdometryNoiseParams noNoise() {
  sim::OdometryNoiseParams n;
  n.xy_std_per_m = n.yaw_std_deg_per_m = n.yaw_std_per_rad = 0;
  return n;
}

struct Registry {
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<SimBase>> bases;
};
Registry& registry() {
  static Registry r;
  return r;
}
}  // namespace

SimBase::SimBase(const sim::DiffDriveLimits& limits, const common::Pose2& start) : robot_(limits, noNoise(), start) {}

void SimBase::setVelocity(double v, double w) {
  std::lock_guard<std::mutex> lock(mutex_);
  robot_.command(v, w);
}

void SimBase::stop(bool emergency) {
  std::lock_guard<std::mutex> lock(mutex_);
  robot_.command(0, 0);
  if (emergency) robot_.halt();  // brakes at once instead of decelerating
  ++stops_;
  if (emergency) ++emergency_stops_;
}

BaseOdometry SimBase::odometry() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return {robot_.T_odom_base(), robot_.v(), robot_.w(), now_s_};
}

void SimBase::advance(double dt, double now_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  robot_.step(dt);
  now_s_ = now_s;
  started_ = true;
}

void SimBase::advanceTo(double now_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (started_ && now_s > now_s_) robot_.step(now_s - now_s_);
  if (!started_ || now_s > now_s_) now_s_ = now_s;
  started_ = true;
}

SimBase::Truth SimBase::truthAt(double now_s) {
  advanceTo(now_s);
  std::lock_guard<std::mutex> lock(mutex_);
  return {robot_.T_world_base(), robot_.v(), robot_.w()};
}

int SimBase::stops() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stops_;
}
int SimBase::emergencyStops() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return emergency_stops_;
}
double SimBase::commandedV() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return robot_.commandedV();
}

void registerSimBase(const std::string& name, std::shared_ptr<SimBase> base) {
  std::lock_guard<std::mutex> lock(registry().mutex);
  registry().bases[name] = std::move(base);
}
void unregisterSimBase(const std::string& name) {
  std::lock_guard<std::mutex> lock(registry().mutex);
  registry().bases.erase(name);
}
std::shared_ptr<SimBase> findSimBase(const std::string& name) {
  std::lock_guard<std::mutex> lock(registry().mutex);
  const auto it = registry().bases.find(name);
  return it == registry().bases.end() ? nullptr : it->second;
}

}  // namespace slamnav::live
