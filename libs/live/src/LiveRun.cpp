#include "slamnav/live/LiveRun.h"

#include <mrpt/core/Clock.h>

#include <chrono>
#include <cmath>

#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Error.h"
#include "slamnav/common/StopRequest.h"
#include "slamnav/io/MeasurementStream.h"
#include "slamnav/live/LiveLocalization.h"
#include "slamnav/live/LiveNavigation.h"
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

/// The base of [base] type = sim, advanced with the wall clock (hostNow), published as
/// "base" for the simulated devices that ride on it.
struct Base {
  std::shared_ptr<SimBase> sim;
  BaseAdapter adapter;
  Base(const BaseParams& p, const sim::RobotParams& robot)
      : sim(std::make_shared<SimBase>(robot.limits, common::Pose2(p.sim_start_x_m, p.sim_start_y_m,
                                                                  p.sim_start_yaw_deg * M_PI / 180))),
        adapter(*sim, p, [] { return hostNow(); }) {
    sim->advanceTo(hostNow());
    registerSimBase("base", sim);
    adapter.startWatchdogThread(std::max(5, p.watchdog_ms / 5));
  }
  ~Base() { unregisterSimBase("base"); }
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
    if (cfg.base.type == "sim") base_ = std::make_unique<Base>(cfg.base, cfg.robot);
    if (opt.map_path.empty()) {
      if (!opt.goals.empty()) throw common::UsageError("live: --goal / --goals need --map (the map to navigate on)");
      session_ = slam::makeMapSession(cfg.map, out);
    } else {
      if (!cfg.navigation)
        throw common::ConfigError(cfg_path(), "live", "navigation_config",
                                  "--map needs the localizer's settings: name the navigator's INI (e.g. navigate.ini)");
      auto map = loadPriorMap(opt.map_path);
      LocalizationOptions lo{opt.initial_pose, cfg.map.pipeline.scan_label, opt.map_path};
      auto loc = std::make_unique<LiveLocalization>(map, cfg.navigation->localizer, lo, out);
      loc_ = loc.get();
      session_ = std::move(loc);
      if (!opt.goals.empty()) {
        if (!base_)
          throw common::ConfigError(cfg_path(), "base", "type", "navigation (--goal) needs a robot base (type = sim)");
        base_->adapter.setPoseSource([this] { return loc_->poseNow(mrpt::Clock::nowDouble()); });
        base_->adapter.setObstacleSource([this] { return loc_->obstaclesNow(); });
        nav_ = std::make_unique<LiveNavigation>(*cfg.navigation, cfg.robot, cfg.live, map, opt.goals, base_->adapter,
                                                *loc_, base_->sim);
      }
    }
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
        if (nav_ && !ending && now >= next_nav_s_) {
          nav_->step(now);
          next_nav_s_ = std::max(next_nav_s_ + nav_->periodS(), now);
          if (nav_->done()) end(r, navigationEnd(), ending);
        }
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
  std::string cfg_path() const { return cfg_.source; }

  std::string navigationEnd() const {
    return "navigation finished: " + std::to_string(nav_->arrived()) + " of " + std::to_string(nav_->goals().size()) +
           " goal(s) reached";
  }

  void end(LiveRunResult& r, const std::string& why, bool& ending) {
    if (nav_ && !nav_->done()) nav_->abort(why, "", hostNow());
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
    base_->sim->advanceTo(now);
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
    if (loc_ && loc_->last()) {
      s.confidence = loc_->last()->confidence;
      s.localization_state = navigation::toString(loc_->last()->state);
    }
    if (nav_) s.navigation = nav_->statusText();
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
    if (nav_) {
      const Json nav = nav_->report();
      j["navigation"] = nav;
      common::writeFileAtomically(out_ + "/navigation.json", nav.dump() + "\n");
      r.goals = nav_->goals().size();
      r.goals_arrived = nav_->arrived();
    }
    common::writeFileAtomically(out_ + "/report.json", j.dump() + "\n");
    r.report = j;
    char buf[120];
    std::snprintf(buf, sizeof buf, " | live %.1f s of data in %.1f s (%.2fx real time), recorded %zu", snap.data_span_s,
                  info.seconds, realTimeFactor(snap), recorder_ ? recorder_->records() : std::size_t{0});
    r.summary = session_->summary() + buf;
    if (nav_) r.summary += " | navigation: " + std::to_string(r.goals_arrived) + " of " + std::to_string(r.goals) +
                           " goal(s) reached";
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
  std::unique_ptr<Base> base_;
  std::unique_ptr<slam::MapSession> session_;
  LiveLocalization* loc_ = nullptr;
  std::unique_ptr<LiveNavigation> nav_;
  double next_nav_s_ = 0;
  StatusLine status_;
  std::vector<std::size_t> events_seen_;
  double first_data_s_ = -1, first_stamp_s_ = 0, last_stamp_s_ = 0, last_data_s_ = -1;
};

}  // namespace

LiveRunResult runLive(const LiveConfig& cfg, const std::string& out_dir, const LiveRunOptions& options) {
  return Run(cfg, out_dir, options).run();
}

}  // namespace slamnav::live
