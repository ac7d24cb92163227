#include "slamnav/live/SensorThread.h"

#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/hwdrivers/CGenericSensor.h>
#include <mrpt/obs/CObservation.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "ReplaySensor.h"
#include "slamnav/common/Error.h"

namespace slamnav::live {

const char* toString(DeviceState s) {
  switch (s) {
    case DeviceState::Starting: return "starting";
    case DeviceState::Working: return "working";
    case DeviceState::Retrying: return "retrying";
    case DeviceState::Failed: return "failed";
    case DeviceState::Finished: return "finished";
  }
  return "?";
}

double hostNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

namespace {
std::string oneLine(const std::string& s) {
  std::string t = s;
  if (const auto m = t.find("Message:"); m != std::string::npos) t = t.substr(m + 8);
  t.erase(0, t.find_first_not_of(" \t\n"));
  const auto nl = t.find('\n');
  return nl == std::string::npos ? t : t.substr(0, nl);
}
}  // namespace

struct SensorThread::Impl {
  DeviceConfig cfg;
  std::size_t index;
  Inbox& inbox;
  ClockGuard clock;
  mrpt::hwdrivers::CGenericSensor::Ptr sensor;
  CSlamnavReplaySensor* replay = nullptr;
  std::thread thread;
  std::atomic<bool> stopping{false};
  std::mutex wake_mutex;
  std::condition_variable wake;
  mutable std::mutex status_mutex;
  DeviceStatus st;

  Impl(const DeviceConfig& c, std::size_t i, Inbox& in, ClockGuardParams cp) : cfg(c), index(i), inbox(in), clock(cp) {
    registerSlamnavDrivers();
    sensor = mrpt::hwdrivers::CGenericSensor::createSensorPtr(cfg.params.driver);
    if (!sensor) throw common::ConfigError("", cfg.section, "driver", "unknown driver '" + cfg.params.driver + "'");
    try {
      mrpt::config::CConfigFileMemory mem(cfg.driver_ini);
      sensor->loadConfig(mem, cfg.section);
    } catch (const std::exception& e) {
      throw common::ConfigError("", cfg.section, "", cfg.params.driver + " rejected its configuration: " + oneLine(e.what()));
    }
    replay = dynamic_cast<CSlamnavReplaySensor*>(sensor.get());
    if (replay) {
      cp.time_scale = replay->speed();
      clock = ClockGuard(cp);
    }
    st.name = cfg.name;
    st.driver = cfg.params.driver;
  }

  void event(const std::string& what) {
    std::lock_guard<std::mutex> lock(status_mutex);
    st.events.push_back({hostNow(), cfg.name + ": " + what});
  }
  void setState(DeviceState s) {
    {
      std::lock_guard<std::mutex> lock(status_mutex);
      st.state = s;
    }
    inbox.poke();
  }
  /// Interruptible sleep; false when stopping.
  bool sleepFor(double s) {
    std::unique_lock<std::mutex> lock(wake_mutex);
    wake.wait_for(lock, std::chrono::duration<double>(s), [&] { return stopping.load(); });
    return !stopping;
  }
  void failed(const std::string& why) {
    std::lock_guard<std::mutex> lock(status_mutex);
    ++st.failures;
    st.last_error = why;
  }

  /// initialize() until it works; false when stopping or out of retries.
  bool connect(bool after_disconnect) {
    double wait = cfg.params.retry_initial_s;
    const double since = hostNow();
    for (int attempt = 1;; ++attempt) {
      try {
        sensor->initialize();
        if (sensor->getState() == mrpt::hwdrivers::CGenericSensor::ssError)
          throw std::runtime_error("driver reports an error state after initialize()");
        if (after_disconnect) {
          std::lock_guard<std::mutex> lock(status_mutex);
          ++st.reconnects;
        }
        if (after_disconnect) event("reconnected after " + std::to_string(hostNow() - since) + " s");
        setState(DeviceState::Working);
        return true;
      } catch (const std::exception& e) {
        failed(oneLine(e.what()));
        if (attempt == 1 || cfg.params.max_retries == 0 || attempt % 10 == 0)
          event("initialize failed (attempt " + std::to_string(attempt) + "): " + oneLine(e.what()));
      }
      if (cfg.params.max_retries > 0 && attempt > cfg.params.max_retries) {
        event("gave up after " + std::to_string(attempt) + " attempts");
        setState(DeviceState::Failed);
        return false;
      }
      setState(DeviceState::Retrying);
      if (!sleepFor(wait)) return false;
      wait = std::min(2 * wait, cfg.params.retry_max_s);
    }
  }

  void deliver() {
    for (auto& [t, obj] : sensor->getObservations()) {
      auto obs = std::dynamic_pointer_cast<mrpt::obs::CObservation>(obj);
      if (!obs) continue;
      const double host = hostNow();
      const double device_s = mrpt::Clock::toDouble(obs->timestamp);
      const ClockVerdict v = clock.check(device_s, host);
      if (v.stamp_s != device_s) obs->timestamp = mrpt::Clock::fromDouble(v.stamp_s);
      {
        std::lock_guard<std::mutex> lock(status_mutex);
        ++st.observations;
        st.last_data_host_s = host;
        if (st.first_stamp_s < 0) st.first_stamp_s = v.stamp_s;
        st.last_stamp_s = v.stamp_s;
        st.clock_offset_s = mrpt::Clock::nowDouble() - v.stamp_s;
        if (v.jump) ++st.clock_jumps;
      }
      if (v.jump) event("clock jump of " + std::to_string(v.jump_s) + " s" + (clock.offset_s() != 0 ? " (rebased)" : " (kept)"));
      inbox.push(index, Sample{obs, v.stamp_s, host}, replay != nullptr);
    }
  }

  void run() {
    if (!connect(false)) return;
    const double rate = sensor->getProcessRate() > 0 ? sensor->getProcessRate() : 100.0;
    const bool flat_out = replay && replay->speed() == 0;
    auto next = std::chrono::steady_clock::now();
    while (!stopping) {
      try {
        sensor->doProcess();
        if (sensor->getState() == mrpt::hwdrivers::CGenericSensor::ssError)
          throw std::runtime_error("driver reports an error state");
        deliver();
      } catch (const std::exception& e) {
        deliver();  // whatever came before the failure
        failed(oneLine(e.what()));
        {
          std::lock_guard<std::mutex> lock(status_mutex);
          ++st.disconnects;
        }
        event("disconnected: " + oneLine(e.what()));
        setState(DeviceState::Retrying);
        if (!sleepFor(cfg.params.retry_initial_s) || !connect(true)) return;
      }
      if (replay && replay->finished()) {
        event("end of log");
        setState(DeviceState::Finished);
        return;
      }
      if (flat_out) continue;
      next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(1.0 / rate));
      const auto now = std::chrono::steady_clock::now();
      if (next < now) next = now;
      std::unique_lock<std::mutex> lock(wake_mutex);
      wake.wait_until(lock, next, [&] { return stopping.load(); });
    }
  }
};

SensorThread::SensorThread(const DeviceConfig& cfg, std::size_t index, Inbox& inbox, const ClockGuardParams& clock)
    : impl_(std::make_unique<Impl>(cfg, index, inbox, clock)) {}

SensorThread::~SensorThread() { stop(); }

void SensorThread::start() {
  if (impl_->thread.joinable()) return;
  impl_->thread = std::thread([this] { impl_->run(); });
}

void SensorThread::stop() {
  {
    std::lock_guard<std::mutex> lock(impl_->wake_mutex);
    impl_->stopping = true;
  }
  impl_->wake.notify_all();
  if (impl_->thread.joinable()) impl_->thread.join();
}

DeviceStatus SensorThread::status() const {
  std::lock_guard<std::mutex> lock(impl_->status_mutex);
  return impl_->st;
}

const DeviceConfig& SensorThread::config() const { return impl_->cfg; }
bool SensorThread::isReplay() const { return impl_->replay != nullptr; }

}  // namespace slamnav::live
