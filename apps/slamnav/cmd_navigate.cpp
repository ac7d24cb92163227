// slamnav navigate: run our navigator headless on one scenario (or every
// scenarios/*.ini of a folder) in the simulator; per run metrics.json,
// run.rawlog, path.png and effective.ini (scenario + navigator sections).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "Command.h"
#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Error.h"
#include "slamnav/config/Loader.h"
#include "slamnav/navigation/ShippedConfig.h"
#include "slamnav/navigation/SimLocalizer.h"
#include "slamnav/navigation/SlamnavNavigator.h"
#include "slamnav/sim/ScenarioRunner.h"

namespace slamnav::app {
namespace {

struct Loaded {
  navigation::NavigatorConfig cfg;
  config::EffectiveConfig effective;
};

// Without --config: the shipped ini/navigate.ini compiled into the binary (not the seed defaults).
Loaded loadConfig(const std::optional<std::string>& path) {
  config::Loader loader(path ? config::IniFile::load(*path)
                             : config::IniFile::fromString(navigation::shippedNavigateIni(),
                                                           navigation::kShippedNavigateIniName));
  Loaded l;
  l.cfg = navigation::loadNavigatorConfig(loader);
  l.effective = loader.effective();
  return l;
}

// One scenario into out_dir; effective.ini gets the navigator's sections after the scenario's.
sim::RunResult runOne(const std::string& file, const std::string& out_dir, const Loaded& l) {
  const sim::Scenario s = sim::loadScenario(file);
  sim::RunOptions o;
  o.output_dir = out_dir;
  o = navigation::withLocalizer(o, l.cfg.localizer, s);
  const sim::RunResult r = sim::runScenario(s, navigation::slamnavFactory(l.cfg), o);
  config::EffectiveConfig eff = s.effective;
  for (const auto& sec : l.effective.sections())
    for (const auto& e : sec.entries) eff.set(sec.name, e.key, e.value, e.doc);
  eff.save(out_dir + "/effective.ini");
  return r;
}

std::string row(const sim::RunResult& r) {
  char b[512];
  std::snprintf(b, sizeof b, "%-24s %-8s %-3s %5.1f %6.1f %5s %3d %5.2f %6.2f  %s", r.scenario.c_str(),
                r.outcome.c_str(), r.expected ? "yes" : "NO", r.time_s, r.path_length_m,
                r.pathRatio() && r.arrived() ? std::to_string(*r.pathRatio()).substr(0, 4).c_str() : "-",
                r.collisions, r.min_clearance_m, r.cpu_ms_mean, r.reason.c_str());
  return b;
}

std::vector<std::string> scenarioFiles(const std::string& dir) {
  const std::vector<std::string> files = sim::scenarioFiles2D(dir);
  if (files.empty()) throw common::UsageError(dir + ": no scenario .ini files");
  return files;
}

int runNavigate(const Args& raw) {
  const Args args = raw.parse({"scenario", "suite", "out", "config"}, {});
  const std::string out = args.required("out");
  const auto scenario = args.option("scenario"), suite = args.option("suite");
  if (bool(scenario) == bool(suite)) throw common::UsageError("navigate: give exactly one of --scenario, --suite");
  const Loaded l = loadConfig(args.option("config"));
  common::ensureDirectory(out);
  if (scenario) {
    const auto r = runOne(*scenario, out, l);
    std::cout << row(r) << "\n-> " << out << "\n";
    return r.expected ? 0 : 1;
  }
  std::cout << "scenario                 outcome  ok   time  path_m ratio col clear cpu_ms  reason\n";
  int unexpected = 0;
  for (const auto& f : scenarioFiles(*suite)) {
    const std::string name = std::filesystem::path(f).stem().string();
    const auto r = runOne(f, out + "/" + name, l);
    unexpected += !r.expected;
    std::cout << row(r) << std::endl;
  }
  std::cout << unexpected << " run(s) not as expected -> " << out << "\n";
  return unexpected ? 1 : 0;
}

}  // namespace

SLAMNAV_COMMAND("navigate", "run the slamnav navigator on simulated scenarios",
                "navigate (--scenario FILE | --suite DIR) --out DIR [--config FILE] (default: the built-in ini/navigate.ini)", runNavigate);

}  // namespace slamnav::app
