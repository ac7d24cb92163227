#include "slamnav/live/LiveRun.h"

#include <chrono>
#include <cmath>

#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Error.h"
#include "slamnav/common/StopRequest.h"
#include "slamnav/io/MeasurementStream.h"
#include "slamnav/live/LiveSource.h"
#include "slamnav/live/Recorder.h"
#include "slamnav/live/SimBase.h"
#include "slamnav/live/StatusLine.h"
#include "slamnav/slam/MapSession.h"

namespace slamnav::live {
namespace {

using common::Json;

Json deviceJson(const DeviceStatus& d, std::size_t queue_drops) {
  Json j = Json::object();
  j["name"] = d.name;
  j["driver"] = d.driver;
  j["state"] = toString(d.state);
  j["observations"] = d.observations;
  j["queue_drops"] = queue_drops;
  j["failures"] = d.failures;
  j["disconnects"] = d.disconnects;
  j["reconnects"] = d.reconnects;
  j["clock_jumps"] = d.clock_jumps;
  j["first_stamp_s"] = d.first_stamp_s;
  j["last_stamp_s"] = d.last_stamp_s;
  j["host_minus_device_clock_s"] = d.clock_offset_s;
  j["last_error"] = d.last_error;
  Json ev = Json::array();
  for (const auto& e : d.events) ev.push(e.what);
  j["events"] = ev;
  return j;
}

/// The base of [base] type = sim, advanced with the wall clock.
struct Base {
  SimBase sim;
  BaseAdapter adapter;
  double last_s;
  Base(const BaseParams& p, double now)
      : adapter(sim, p, [] { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }),
        last_s(now) {
    adapter.startWatchdogThread(std::max(5, p.watchdog_ms / 5));
  }
};

class Run {
 public:
  Run(const LiveConfig& cfg, const std::string& out, const LiveRunOptions& opt)
      : cfg_(cfg), out_(out), opt_(opt), t0_(hostNow()) {
    if (cfg.live.record) recorder_ = std::make_unique<Recorder>(out + "/recording.rawlog");
    auto tap = [this](const mrpt::obs::CObservation& o) {
      if (recorder_) recorder_->write(o);
    };
    auto src = std::make_unique<LiveSource>(cfg.devices, cfg.live, tap);
    source_ = src.get();
    stream_ = std::make_unique<io::MeasurementStream>(std::move(src), cfg.map.ingest, "live");
    session_ = slam::makeMapSession(cfg.map, out);
    if (cfg.base.type == "sim") base_ = std::make_unique<Base>(cfg.base, t0_);
    duration_s_ = opt.duration_s >= 0 ? opt.duration_s : cfg.live.duration_s;
  }

  LiveRunResult run() {
    LiveRunResult r;
    t0_ = hostNow();
    source_->start();
    double next_status = t0_ + cfg_.live.status_period_s;
    bool ending = false;
    try {
      for (;;) {
        const double now = hostNow();
        if (!ending && common::stopRequested()) end(r, "interrupted", ending), r.interrupted = true;
        if (!ending && duration_s_ > 0 && now - t0_ >= duration_s_) end(r, "duration reached", ending);
        if (auto m = stream_->poll()) {
          if (first_data_s_ < 0) first_data_s_ = now, first_stamp_s_ = m->stamp_s;
          last_stamp_s_ = m->stamp_s;
          last_data_s_ = now;
          session_->add(*m);
        } else if (stream_->ended()) {
          break;
        }
        safety(now);
        printEvents();
        if (now >= next_status && opt_.status) {
          *opt_.status << "\r" << status_.update(snapshot(now)) << "\033[K" << std::flush;
          next_status = now + cfg_.live.status_period_s;
        }
      }
      if (!ending) r.stop_reason = "every device ended";
    } catch (const common::InputError& e) {
      r.stop_reason = e.what();
      r.complete = false;
      if (opt_.status) *opt_.status << "\nslamnav live: warning: " << e.what() << " (mapping what came before it)\n";
    }
    source_->requestEnd();
    printEvents();
    if (opt_.status) *opt_.status << "\r" << status_.update(snapshot(hostNow())) << "\033[K\n";
    return finish(r);
  }

 private:
  void end(LiveRunResult& r, const std::string& why, bool& ending) {
    r.stop_reason = why;
    ending = true;
    source_->requestEnd();
  }

  /// Sensor loss -> emergency stop; the simulated base moves on wall time.
  void safety(double now) {
    if (!base_) return;
    std::vector<std::string> lost;
    const auto devices = source_->devices();
    for (std::size_t d : source_->lostDevices(now))
      if (cfg_.devices[d].params.required) lost.push_back(devices[d].name);
    base_->adapter.setSensorLoss(lost, now - t0_);
    base_->sim.advance(now - base_->last_s, now);
    base_->last_s = now;
  }

  void printEvents() {
    const auto devices = source_->devices();
    events_seen_.resize(devices.size(), 0);
    for (std::size_t i = 0; i < devices.size(); ++i)
      for (; events_seen_[i] < devices[i].events.size(); ++events_seen_[i])
        if (opt_.status) *opt_.status << "\r\033[K" << "slamnav live: " << devices[i].events[events_seen_[i]].what << "\n";
  }

  LiveSnapshot snapshot(double now) const {
    LiveSnapshot s;
    s.wall_s = now - t0_;
    s.frames = session_->frames();
    s.devices = source_->devices();
    for (std::size_t i = 0; i < s.devices.size(); ++i) s.queue_drops.push_back(source_->queueDrops(i));
    for (const auto& l : stream_->report().labels) s.stream_drops += l.dropped_late + l.dropped_stamp;
    s.merge = source_->merge();
    if (first_data_s_ >= 0) {
      s.data_span_s = last_stamp_s_ - first_stamp_s_;
      // From the start of the devices, not the first delivery: the reorder window delays that.
      s.data_wall_s = (last_data_s_ > first_data_s_ ? last_data_s_ : now) - t0_;
    }
    s.estop = base_ && base_->adapter.emergencyStopped();
    return s;
  }

  LiveRunResult finish(LiveRunResult r) {
    slam::RunInfo info;
    info.input = "live";
    info.format = "live";
    info.stop_reason = r.stop_reason;
    info.complete = r.complete;
    info.seconds = hostNow() - t0_;
    const LiveSnapshot snap = snapshot(hostNow());
    if (recorder_) recorder_->close();
    Json j = session_->finish(info);
    Json live = Json::object();
    Json devs = Json::array();
    for (std::size_t i = 0; i < snap.devices.size(); ++i) devs.push(deviceJson(snap.devices[i], snap.queue_drops[i]));
    live["devices"] = devs;
    live["released"] = snap.merge.released;
    live["merge_latency_mean_s"] = snap.merge.meanLatency();
    live["merge_latency_max_s"] = snap.merge.latency_max_s;
    live["reorder_window_s"] = cfg_.map.ingest.input.reorder_window_s;
    live["stream_dropped"] = snap.stream_drops;
    live["data_span_s"] = snap.data_span_s;
    live["real_time_factor"] = realTimeFactor(snap);
    live["recording"] = recorder_ ? Json(recorder_->path()) : Json();
    live["recorded"] = recorder_ ? recorder_->records() : 0;
    if (base_) {
      const BaseCounters c = base_->adapter.counters();
      Json b = Json::object();
      b["commands"] = c.commands;
      b["refused"] = c.refused;
      b["watchdog_stops"] = c.watchdog_stops;
      b["emergency_stops"] = c.estops;
      b["releases"] = c.releases;
      Json ev = Json::array();
      for (const auto& e : base_->adapter.events()) ev.push(e);
      b["events"] = ev;
      live["base"] = b;
    }
    j["live"] = live;
    common::writeFileAtomically(out_ + "/report.json", j.dump() + "\n");
    r.report = j;
    char buf[120];
    std::snprintf(buf, sizeof buf, " | live %.1f s of data in %.1f s (%.2fx real time), recorded %zu", snap.data_span_s,
                  info.seconds, realTimeFactor(snap), recorder_ ? recorder_->records() : std::size_t{0});
    r.summary = session_->summary() + buf;
    return r;
  }

  const LiveConfig& cfg_;
  std::string out_;
  LiveRunOptions opt_;
  double t0_;
  double duration_s_ = 0;
  std::unique_ptr<Recorder> recorder_;
  LiveSource* source_ = nullptr;
  std::unique_ptr<io::MeasurementStream> stream_;
  std::unique_ptr<slam::MapSession> session_;
  std::unique_ptr<Base> base_;
  StatusLine status_;
  std::vector<std::size_t> events_seen_;
  double first_data_s_ = -1, first_stamp_s_ = 0, last_stamp_s_ = 0, last_data_s_ = -1;
};

}  // namespace

LiveRunResult runLive(const LiveConfig& cfg, const std::string& out_dir, const LiveRunOptions& options) {
  return Run(cfg, out_dir, options).run();
}

}  // namespace slamnav::live
