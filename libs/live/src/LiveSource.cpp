#include "slamnav/live/LiveSource.h"

#include <mrpt/obs/CObservation.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>

namespace slamnav::live {

struct LiveSource::Impl {
  LiveParams params;
  Tap tap;
  Inbox inbox;
  std::vector<std::unique_ptr<SensorThread>> threads;
  std::atomic<bool> ending{false};
  double start_host_s = hostNow();
  mutable std::mutex stats_mutex;
  MergeStats stats;
  std::size_t record = 0;

  Impl(const std::vector<DeviceConfig>& devices, const LiveParams& p, Tap t)
      : params(p), tap(std::move(t)), inbox(devices.size(), static_cast<std::size_t>(p.queue_capacity)) {
    ClockGuardParams clock;
    clock.policy = p.clock_jump_policy == "keep" ? ClockJumpPolicy::Keep : ClockJumpPolicy::Rebase;
    clock.backward_tolerance_s = p.clock_backward_tolerance_s;
    clock.forward_tolerance_s = p.clock_forward_tolerance_s;
    for (std::size_t i = 0; i < devices.size(); ++i)
      threads.push_back(std::make_unique<SensorThread>(devices[i], i, inbox, clock));
  }

  /// Should the merge wait for device d (it is delivering, or just starting)?
  bool delivering(std::size_t d, double now) const {
    const DeviceStatus s = threads[d]->status();
    if (s.state != DeviceState::Working && s.state != DeviceState::Starting) return false;
    const double since = s.last_data_host_s < 0 ? start_host_s : s.last_data_host_s;
    return now - since < params.sensor_timeout_ms * 1e-3;
  }

  bool allEnded() const {
    for (const auto& t : threads) {
      const DeviceState s = t->status().state;
      if (s != DeviceState::Finished && s != DeviceState::Failed) return false;
    }
    return true;
  }
};

LiveSource::LiveSource(const std::vector<DeviceConfig>& devices, const LiveParams& params, Tap tap)
    : impl_(std::make_unique<Impl>(devices, params, std::move(tap))) {}

LiveSource::~LiveSource() {
  impl_->inbox.close();
  for (auto& t : impl_->threads) t->stop();
}

void LiveSource::start() {
  impl_->start_host_s = hostNow();
  for (auto& t : impl_->threads) t->start();
}

void LiveSource::requestEnd() {
  impl_->ending = true;
  impl_->inbox.close();
  for (auto& t : impl_->threads) t->stop();
}

std::optional<std::vector<io::SourceMeasurement>> LiveSource::read(io::StreamReport& report) {
  Impl& I = *impl_;
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(I.params.read_timeout_ms);
  const double merge_wait_s = I.params.merge_wait_ms * 1e-3;
  std::vector<Sample> out;
  {
    auto lock = I.inbox.lock();
    auto& qs = I.inbox.queues(lock);
    for (;;) {
      const bool ending = I.ending;
      const bool ended = ending || I.allEnded();
      std::size_t c = qs.size();
      for (std::size_t d = 0; d < qs.size(); ++d)
        if (!qs[d].empty() && (c == qs.size() || qs[d].front().stamp_s < qs[c].front().stamp_s)) c = d;
      const double now = hostNow();
      if (c == qs.size()) {
        if (ended) return std::nullopt;
      } else {
        bool ready = ended || now - qs[c].front().host_s >= merge_wait_s;
        if (!ready) {
          ready = true;
          for (std::size_t d = 0; d < qs.size() && ready; ++d)
            if (d != c && qs[d].empty() && I.delivering(d, now)) ready = false;
        }
        if (ready) {
          out.push_back(std::move(qs[c].front()));
          qs[c].pop_front();
          I.inbox.tookSome(lock);
          break;
        }
      }
      if (std::chrono::steady_clock::now() >= until) break;
      auto wake = until;
      if (c != qs.size()) {
        const double left = qs[c].front().host_s + merge_wait_s - now;
        wake = std::min(wake, std::chrono::steady_clock::now() +
                                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(std::max(0.0, left))));
      }
      // Devices change state without pushing: look again at least every 20 ms.
      wake = std::min(wake, std::chrono::steady_clock::now() + std::chrono::milliseconds(20));
      I.inbox.waitUntil(lock, wake);
    }
  }
  std::vector<io::SourceMeasurement> record;
  for (auto& s : out) {
    const double latency = hostNow() - s.host_s;
    {
      std::lock_guard<std::mutex> lock(I.stats_mutex);
      ++I.stats.released;
      I.stats.latency_sum_s += latency;
      I.stats.latency_max_s = std::max(I.stats.latency_max_s, latency);
    }
    if (I.tap) I.tap(*s.obs);
    record.push_back(io::measurementFromObservation(s.obs, I.record++));
  }
  report.records = I.record;
  return record;
}

std::vector<DeviceStatus> LiveSource::devices() const {
  std::vector<DeviceStatus> v;
  for (const auto& t : impl_->threads) v.push_back(t->status());
  return v;
}

std::size_t LiveSource::queueDrops(std::size_t device) const { return impl_->inbox.dropped(device); }

MergeStats LiveSource::merge() const {
  std::lock_guard<std::mutex> lock(impl_->stats_mutex);
  return impl_->stats;
}

std::vector<std::size_t> LiveSource::lostDevices(double now) const {
  std::vector<std::size_t> lost;
  for (std::size_t d = 0; d < impl_->threads.size(); ++d) {
    const DeviceStatus s = impl_->threads[d]->status();
    if (s.state == DeviceState::Finished) continue;
    const double since = s.last_data_host_s < 0 ? impl_->start_host_s : s.last_data_host_s;
    if (s.state == DeviceState::Failed || now - since >= impl_->params.sensor_timeout_ms * 1e-3) lost.push_back(d);
  }
  return lost;
}

}  // namespace slamnav::live
