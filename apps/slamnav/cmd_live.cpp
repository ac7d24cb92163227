// slamnav live: SLAM live from MRPT sensor drivers (or the replay / simulated
// devices) through the same stream and mapping session as `slamnav map`,
// recording as it goes; with --map, localization on that map instead, and with
// --goal / --goals, navigation there through the robot base adapter.
#include <iostream>

#include "Command.h"
#include "DriverCommands.h"
#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/StopRequest.h"
#include "slamnav/config/Loader.h"
#include "slamnav/live/Goals.h"
#include "slamnav/live/LiveConfig.h"
#include "slamnav/live/LiveRun.h"

namespace slamnav::app {
namespace {

void printPlan(const live::LiveConfig& cfg) {
  for (const auto& d : cfg.devices)
    std::cout << "device " << d.name << ": " << d.params.driver
              << (d.driver_checked ? " (configuration accepted)" : " (not constructed without hardware: keys unchecked)")
              << (d.params.required ? ", required" : "") << "\n";
  std::cout << "pipeline " << cfg.map.pipeline.type << ", base " << cfg.base.type
            << ", recording " << (cfg.live.record ? "on" : "off")
            << (cfg.navigation ? ", navigation settings " + cfg.navigation_path : std::string()) << "\n";
}

/// --map, --initial-pose, --goal (repeatable), --goals FILE.
void taskOptions(const Args& args, live::LiveRunOptions& opt) {
  opt.map_path = args.option("map").value_or("");
  if (const auto p = args.option("initial-pose")) opt.initial_pose = live::parsePose(*p, "initial-pose");
  for (const auto& g : args.options("goal")) opt.goals.push_back(live::parseGoal(g));
  if (const auto f = args.option("goals"))
    for (auto& g : live::loadGoalsFile(*f)) opt.goals.push_back(std::move(g));
  if (opt.map_path.empty() && (opt.initial_pose || !opt.goals.empty()))
    throw common::UsageError("live: --initial-pose, --goal and --goals need --map");
}

int runLiveCommand(const Args& raw) {
  const Args args = raw.parse({"config", "out", "duration-s", "map", "initial-pose", "goal", "goals"}, {"dry-run"});
  const std::string cfg_path = args.required("config");
  config::Loader loader(config::IniFile::load(cfg_path));
  const live::LiveConfig cfg = live::loadLiveConfig(loader);
  live::LiveRunOptions opt;
  taskOptions(args, opt);
  if (args.flag("dry-run")) {
    printPlan(cfg);
    if (const auto out = args.option("out")) {
      common::ensureDirectory(*out);
      live::effectiveConfig(loader, cfg).save(*out + "/effective.ini");
    }
    std::cout << "live: " << cfg_path << " is valid (dry run, nothing started)\n";
    return 0;
  }
  const std::string out = args.required("out");
  common::ensureDirectory(out);
  live::effectiveConfig(loader, cfg).save(out + "/effective.ini");
  common::installStopHandler();
  opt.duration_s = args.number("duration-s").value_or(-1);
  opt.status = &std::cerr;
  const live::LiveRunResult r = live::runLive(cfg, out, opt);
  std::cout << "live: " << r.summary << " -> " << out << " (" << r.stop_reason << ")\n";
  if (r.interrupted) return 130;
  return r.complete && r.goals_arrived == r.goals ? 0 : 1;
}

}  // namespace

SLAMNAV_COMMAND("live", kLiveSummary, kLiveUsage, runLiveCommand);

}  // namespace slamnav::app
