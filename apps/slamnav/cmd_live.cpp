// slamnav live: SLAM from MRPT hardware drivers (or the replay sensor) through
// the same stream and mapping session as `slamnav map`, recording as it goes.
#include <iostream>

#include "Command.h"
#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/StopRequest.h"
#include "slamnav/config/Loader.h"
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
            << ", recording " << (cfg.live.record ? "on" : "off") << "\n";
}

int runLiveCommand(const Args& raw) {
  const Args args = raw.parse({"config", "out", "duration-s"}, {"dry-run"});
  const std::string cfg_path = args.required("config");
  config::Loader loader(config::IniFile::load(cfg_path));
  const live::LiveConfig cfg = live::loadLiveConfig(loader);
  if (args.flag("dry-run")) {
    printPlan(cfg);
    if (const auto out = args.option("out")) {
      common::ensureDirectory(*out);
      loader.effective().save(*out + "/effective.ini");
    }
    std::cout << "live: " << cfg_path << " is valid (dry run, nothing started)\n";
    return 0;
  }
  const std::string out = args.required("out");
  common::ensureDirectory(out);
  loader.effective().save(out + "/effective.ini");
  common::installStopHandler();
  live::LiveRunOptions opt;
  opt.duration_s = args.number("duration-s").value_or(-1);
  opt.status = &std::cerr;
  const live::LiveRunResult r = live::runLive(cfg, out, opt);
  std::cout << "live: " << r.summary << " -> " << out << " (" << r.stop_reason << ")\n";
  return r.interrupted ? 130 : (r.complete ? 0 : 1);
}

}  // namespace

SLAMNAV_COMMAND("live", "SLAM live from MRPT sensor drivers (or a log through the replay sensor), recording as it goes",
                "live --config ini/live-X.ini --out DIR [--duration-s S] | --config ini/live-X.ini --dry-run [--out DIR]",
                runLiveCommand);

}  // namespace slamnav::app
