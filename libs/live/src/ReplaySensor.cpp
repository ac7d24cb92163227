#include "ReplaySensor.h"

#include <mrpt/obs/CObservation.h>

#include <cmath>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "SimDevices.h"
#include "slamnav/common/Error.h"

namespace slamnav::live {

IMPLEMENTS_GENERIC_SENSOR(CSlamnavReplaySensor, slamnav::live)

void registerSlamnavDrivers() {
  static std::once_flag once;
  std::call_once(once, [] {
    CSlamnavReplaySensor::doRegister();
    CSlamnavSimLidar::doRegister();
    CSlamnavSimOdometry::doRegister();
  });
}

void CSlamnavReplaySensor::loadConfig_sensorSpecific(const mrpt::config::CConfigFileBase& cfg,
                                                    const std::string& section) {
  file_ = cfg.read_string(section, "file", "", true);
  const std::string speed = cfg.read_string(section, "speed", "1");
  if (speed == "max") {
    speed_ = 0;
  } else {
    char* end = nullptr;
    speed_ = std::strtod(speed.c_str(), &end);
    if (end == speed.c_str() || *end != '\0' || !(speed_ > 0))
      throw std::invalid_argument("speed = " + speed + ": expected a positive number or 'max'");
  }
  std::stringstream ls(cfg.read_string(section, "labels", ""));
  for (std::string l; std::getline(ls, l, ',');)
    if (!l.empty()) labels_.insert(l);
  restamp_ = cfg.read_bool(section, "restamp", false);
  max_duration_s_ = cfg.read_double(section, "max_duration_s", 0);
  faults_.disconnect_at_obs = cfg.read_uint64_t(section, "fault_disconnect_at_obs", 0);
  faults_.disconnect_lost_obs = cfg.read_uint64_t(section, "fault_disconnect_lost_obs", 0);
  faults_.disconnect_s = cfg.read_double(section, "fault_disconnect_s", 0);
  faults_.clock_jump_at_obs = cfg.read_uint64_t(section, "fault_clock_jump_at_obs", 0);
  faults_.clock_jump_s = cfg.read_double(section, "fault_clock_jump_s", 0);
  if (max_duration_s_ < 0) throw std::invalid_argument("max_duration_s must be >= 0");
  if (faults_.disconnect_s < 0) throw std::invalid_argument("fault_disconnect_s must be >= 0");
}

void CSlamnavReplaySensor::initialize() {
  if (disconnected_) {
    if (Clock::now() < down_until_) throw std::runtime_error("replay device not reachable (injected outage)");
    disconnected_ = false;
    catching_up_ = speed_ > 0;
    m_state = ssWorking;
    return;
  }
  if (source_) return;
  source_ = io::openLogSource(file_, io::IngestParams{});
  m_state = ssWorking;
}

bool CSlamnavReplaySensor::fillAhead() {
  while (ahead_.empty()) {
    auto record = source_->read(scratch_);
    if (!record) return false;
    for (auto& sm : *record)
      if (labels_.empty() || labels_.count(sm.m.label)) ahead_.push_back(std::move(sm));
  }
  return true;
}

void CSlamnavReplaySensor::emit(io::SourceMeasurement sm) {
  auto obs = sm.m.obs;
  if (faults_.clock_jump_at_obs > 0 && emitted_ + 1 >= faults_.clock_jump_at_obs)
    obs->timestamp = mrpt::Clock::fromDouble(mrpt::Clock::toDouble(obs->timestamp) + faults_.clock_jump_s);
  if (restamp_) obs->timestamp = mrpt::Clock::fromDouble(mrpt::Clock::toDouble(obs->timestamp) + restamp_offset_s_);
  appendObservation(obs);
  ++emitted_;
}

void CSlamnavReplaySensor::doProcess() {
  if (!source_ || disconnected_) throw std::runtime_error("replay device not initialized");
  if (finished_) return;
  const auto now = Clock::now();
  // A truncated log ends the replay like an unplugged device would: what was read is kept.
  for (int batch = 0; batch < 1000; ++batch) {
    bool more = false;
    try {
      more = fillAhead();
    } catch (const common::InputError&) {
      more = false;
    }
    if (!more) {
      finished_ = true;
      return;
    }
    const double stamp = mrpt::Clock::toDouble(ahead_.front().m.obs->timestamp);
    if (!started_) {
      started_ = true;
      first_stamp_s_ = stamp;
      start_ = now;
      restamp_offset_s_ = mrpt::Clock::nowDouble() - stamp;
    }
    if (max_duration_s_ > 0 && stamp - first_stamp_s_ > max_duration_s_) {
      finished_ = true;
      return;
    }
    const double behind_s = std::chrono::duration<double>(now - start_).count() * speed_ - (stamp - first_stamp_s_);
    if (speed_ > 0 && behind_s < 0) return;
    // Back from an outage at a paced speed: what the device would have sent meanwhile is lost, as on hardware.
    if (catching_up_ && behind_s > 0.05 * speed_) {
      ahead_.pop_front();
      ++skipped_;
      continue;
    }
    catching_up_ = false;
    if (!fault_done_ && faults_.disconnect_at_obs > 0 && emitted_ >= faults_.disconnect_at_obs) {
      fault_done_ = true;
      for (std::size_t i = 0; i < faults_.disconnect_lost_obs && fillAhead(); ++i) ahead_.pop_front(), ++skipped_;
      disconnected_ = true;
      m_state = ssError;
      down_until_ = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(faults_.disconnect_s));
      throw std::runtime_error("replay device disconnected (injected fault)");
    }
    emit(std::move(ahead_.front()));
    ahead_.pop_front();
    if (speed_ == 0) return;  // one at a time: the thread applies backpressure
  }
}

}  // namespace slamnav::live
