// bench_navigation [--only NAME] [--navigator KEY] [--out DIR] [--trials N] [--no-docs]: runs every
// scenarios/*.ini with each navigator and writes the comparison table into
// docs/benchmarks.md (section "navigation"). Outputs per run in
// DIR/<scenario>/<navigator>/: run.rawlog, path.png, metrics.json, effective.ini.
#include <algorithm>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Error.h"
#include "slamnav/common/MarkedSection.h"
#include "slamnav/config/Loader.h"
#include "slamnav/navigation/SimLocalizer.h"
#include "slamnav/navigation/SlamnavNavigator.h"
#include "slamnav/sim/MrptReactiveNavigator.h"
#include "slamnav/sim/ScenarioRunner.h"

using namespace slamnav;

namespace {

struct Contender {
  std::string key;  ///< folder name
  sim::NavigatorFactory factory;
};

struct Args {
  std::string only, navigator, out = "bench-navigation-out";  ///< navigator: run only this contender (no docs)
  int trials = 3;  ///< runs per scenario with different noise seeds
  int first_trial = 0;  ///< trial numbers start here (outputs are written for the first)
  bool docs = true;
};

/// Totals of one navigator over every scenario and trial.
struct Tally {
  int runs = 0, expected = 0, arrived = 0, collisions = 0, within_105 = 0, with_ratio = 0;
  double ratio_sum = 0, static_ratio_sum = 0, ratio_max = 0, cpu_sum = 0;
  void add(const sim::RunResult& r) {
    ++runs;
    expected += r.expected;
    collisions += r.collisions;
    cpu_sum += r.cpu_ms_mean;
    if (r.arrived()) ++arrived;
    if (r.arrived() && r.pathRatio() && r.static_optimal_length_m) {
      ++with_ratio;
      ratio_sum += *r.pathRatio();
      ratio_max = std::max(ratio_max, *r.pathRatio());
      static_ratio_sum += r.path_length_m / *r.static_optimal_length_m;
      within_105 += *r.pathRatio() <= 1.05;
    }
  }
};

// Trial k shifts every noise seed by k (same scenario, different noise draws).
sim::Scenario withTrial(sim::Scenario s, int k) {
  s.odometry.seed += k;
  s.lidar.seed += k;
  s.localization.seed += k;
  return s;
}

Args parseArgs(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--only" && i + 1 < argc) a.only = argv[++i];
    else if (s == "--out" && i + 1 < argc) a.out = argv[++i];
    else if (s == "--trials" && i + 1 < argc) a.trials = std::max(1, std::atoi(argv[++i]));
    else if (s == "--no-docs") a.docs = false;
    else if (s == "--navigator" && i + 1 < argc) a.navigator = argv[++i];
    else if (s == "--first-trial" && i + 1 < argc) a.first_trial = std::max(0, std::atoi(argv[++i]));
    else throw common::UsageError(
        "usage: bench_navigation [--only NAME] [--navigator mrpt_reactive|mrpt_reactive_planner|slamnav] [--out DIR] "
        "[--trials N] [--first-trial K] [--no-docs]");
  }
  return a;
}

std::vector<std::string> scenarioFiles(const std::string& only) {
  std::vector<std::string> files;
  for (const auto& f : sim::scenarioFiles2D(std::string(SLAMNAV_SOURCE_DIR) + "/scenarios"))
    if (only.empty() || std::filesystem::path(f).stem() == only) files.push_back(f);
  return files;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string row(const sim::RunResult& r, const sim::Scenario& s) {
  std::ostringstream o;
  const std::string outcome = r.outcome + (r.outcome == "arrived" ? "" : " (" + r.reason + ")");
  o << "| " << s.name << " | " << s.scenario.expect << " | " << r.navigator << " | " << (r.expected ? "yes" : "**no**")
    << " | " << outcome << " | " << r.collisions << " | " << (r.arrived() ? fmt("%.1f", r.time_s) : "–") << " | "
    << fmt("%.1f", r.path_length_m) << " / " << (r.optimal_length_m ? fmt("%.1f", *r.optimal_length_m) : "no path")
    << " | " << (r.pathRatio() && r.arrived() ? fmt("%.2f", *r.pathRatio()) : "–") << " | "
    << (r.static_optimal_length_m ? fmt("%.1f", *r.static_optimal_length_m) : "no path") << " | "
    << (r.static_optimal_length_m && r.arrived() ? fmt("%.2f", r.path_length_m / *r.static_optimal_length_m) : "–")
    << " | "
    << fmt("%.2f", r.min_clearance_m) << " | " << fmt("%.1f", r.cpu_ms_mean) << " / " << fmt("%.0f", r.cpu_ms_max)
    << " |\n";
  return o.str();
}

// pose_source = localization: our localizer's report against ground truth (same localizer for every navigator).
std::string localizationRow(const sim::RunResult& r, const sim::Scenario& s) {
  const auto& L = r.localization;
  std::ostringstream o;
  int people = 0;
  for (const auto& [name, p] : s.obstacles) people += p.type == "pedestrian";
  std::string world = s.unmapped.count() ? std::to_string(s.unmapped.count()) + " unmapped boxes" : "as mapped";
  if (people) world += ", " + std::to_string(people) + " people";
  o << "| " << s.name << " | " << r.navigator << " | " << (r.expected ? "yes" : "**no**") << " | "
    << s.localization.initial_pose << (s.kidnap.enabled() ? ", kidnapped at " + fmt("%.0f s", s.kidnap.at_s) : "")
    << " | " << world << " | " << fmt("%.3f", L.error_mean_m) << " / " << fmt("%.2f", L.error_max_m) << " | "
    << fmt("%.1f", L.yaw_error_max_deg) << " | " << fmt("%.2f", L.confidence_mean) << " / "
    << fmt("%.2f", L.confidence_min) << " | " << L.lost_events << " | " << L.relocalizations << " | "
    << L.relocalization_failures << " | " << fmt("%.1f", L.time_lost_s) << " | " << fmt("%.1f", L.cpu_ms_mean)
    << " / " << fmt("%.0f", L.cpu_ms_max) << " |\n";
  return o.str();
}

// Time to goal of each navigator over the runs where it and MRPT + planner both arrived.
struct TimeRatio {
  double sum = 0;
  int n = 0;
};

std::string table(const std::vector<std::string>& rows, const std::vector<std::string>& loc_rows,
                  const std::vector<Contender>& contenders, const std::vector<Tally>& tallies,
                  const std::vector<TimeRatio>& time_ratios, int trials) {
  std::ostringstream o;
  o << "## Navigation: scenario suite in the 2D simulator\n\n"
    << "Reproduce: `cd build-nav && bin/bench_navigation` (a build with `-DSLAMNAV_BUILD_BENCHMARKS=ON`) (all 2D `scenarios/*.ini`, 3 trials; per run `run.rawlog`, "
       "`path.png`, `metrics.json`, `effective.ini` in `build-nav/bench-navigation-out/<scenario>/<navigator>/`). "
       "slamnav runs with the shipped `ini/navigate.ini`; with `pose_source = localization` every navigator gets "
       "its pose from our localizer (`[localizer]` of the same file). The intel_* scenarios run on a map made by "
       "`slamnav map` (`maps/INTEL_SLAMNAV.md`).\n"
    << "Peer: MRPT 2.5.8 `CReactiveNavigationSystem` with MRPT's own `reactive2d_config.ini` (holonomic method "
       "CHolonomicFullEval, its default), robot limits from the scenario, footprint given to MRPT as a polygon "
       "(its diff-drive PTGs ignore a circular radius) grown by a 3 cm margin; `+ PlannerSimple2D`: MRPT's "
       "wavefront planner on the prior map, planned once at the start, its path sent as skippable waypoints.\n"
    << "Simulated time at the scenario's fixed period; differential-drive robot with acceleration limits, "
       "odometry noise, lidar with range noise, moving obstacles in the scan. Shortest routes: exact 8-connected "
       "grid Dijkstra on the simulated world inflated by the robot radius, pulled taut by line-of-sight shortcuts "
       "(ratios slightly below 1 are possible: the robot may cut closer than the inflated grid allows). "
       "**optimal** (the `ratio` column and the summary) is the optimal length *given the run's events* "
       "(`optimal_length_m` in metrics.json): with a door closing mid-run or a kidnapping, the ground-truth "
       "distance driven until the last event + the shortest route from where the robot was just after it (a "
       "kidnapping: the landing pose; the carry itself is not driven distance) through the goals not reached yet "
       "on the world as it is after the event; without events the shortest route from the start. The robot's "
       "path is measured in full either way. **static optimal** (`static_optimal_length_m`) is the previous, "
       "event-blind reference: from the start with every door drawn closed. Collisions: "
       "separate contact episodes (map and closed doors are solid, the robot halts on contact). Clearance: footprint to the nearest occupied cell or moving obstacle, capped at 2 m. CPU: "
       "navigator cycle, mean / max ms.\n\n"
    << "Summary over " << trials << " trials per scenario (trial k adds k to every noise seed); the table "
       "below shows trial 0.\n\n"
    << "| navigator | runs as expected | arrived | collisions (episodes) | mean path / optimal (arrived) "
       "| max path / optimal | arrived within 1.05 x optimal | mean path / static optimal "
       "| time to goal / MRPT + planner's (both arrived) | mean cpu ms/cycle |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < contenders.size(); ++i) {
    const Tally& t = tallies[i];
    const TimeRatio& tr = time_ratios[i];
    o << "| " << contenders[i].key << " | " << t.expected << " / " << t.runs << " | " << t.arrived << " | "
      << t.collisions << " | " << (t.with_ratio ? fmt("%.3f", t.ratio_sum / t.with_ratio) : "–") << " | "
      << (t.with_ratio ? fmt("%.2f", t.ratio_max) : "–") << " | " << t.within_105 << " / " << t.with_ratio << " | "
      << (t.with_ratio ? fmt("%.3f", t.static_ratio_sum / t.with_ratio) : "–") << " | "
      << (tr.n ? fmt("%.2f", tr.sum / tr.n) + " (" + std::to_string(tr.n) + " runs)" : "–") << " | "
      << fmt("%.2f", t.runs ? t.cpu_sum / t.runs : 0.0) << " |\n";
  }
  o << "\n| scenario | expect | navigator | as expected | outcome | collisions | time to goal s | path / optimal m "
       "| ratio | static optimal m | static ratio | min clearance m | cpu ms |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) o << r;
  o << "\n### Localization on the prior map (scenarios with `pose_source = localization`, trial 0)\n\n"
    << "Our localizer (`libs/navigation/Localizer`: odometry prediction + point-to-line ICP against the map, "
       "confidence, lost detection, tiled branch-and-bound global relocalization) gives every navigator its pose "
       "from the simulated scan and drifting odometry; while lost the navigator gets no pose (slamnav's navigator "
       "then brakes and spins in place, scan-checked, so the relocalizer sees new headings, and fails as "
       "`localization lost` after `[navigator] lost_timeout_s`; MRPT's navigators stop). World: `as mapped` = the "
       "simulator ray-casts exactly the prior map the localizer matches; `unmapped boxes` = static clutter "
       "(`[unmapped]` of the scenario) only in the simulated world, never in the localizer's or planner's map; "
       "people = pedestrians in the scan. Error: reported position vs ground truth over the cycles with a pose (a "
       "kidnapping counts until it is detected). CPU: localizer per cycle, mean / max ms (relocalizations are the "
       "maxima).\n\n"
    << "| scenario | navigator | as expected | start / events | world | position error mean / max m | yaw error max deg "
       "| confidence mean / min | lost | relocalized | failed relocalizations | time lost s | cpu ms |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : loc_rows) o << r;
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args args = parseArgs(argc, argv);
    sim::MrptReactiveOptions alone, planned;
    alone.ptg_cache_dir = planned.ptg_cache_dir = args.out + "/ptg_cache";
    planned.use_planner = true;
    // The slamnav navigator (libs/navigation) with the shipped ini/navigate.ini.
    config::Loader nav_ini(config::IniFile::load(std::string(SLAMNAV_SOURCE_DIR) + "/ini/navigate.ini"));
    const navigation::NavigatorConfig nav_cfg = navigation::loadNavigatorConfig(nav_ini);
    const std::vector<Contender> contenders = {
        {"mrpt_reactive", sim::mrptReactiveFactory(alone)},
        {"mrpt_reactive_planner", sim::mrptReactiveFactory(planned)},
        {"slamnav", navigation::slamnavFactory(nav_cfg)}};
    common::ensureDirectory(args.out + "/ptg_cache");
    const navigation::LocalizerParams& localizer = nav_cfg.localizer;
    std::vector<std::string> rows, loc_rows;
    std::vector<Tally> tallies(contenders.size());
    std::vector<TimeRatio> time_ratios(contenders.size());
    for (const auto& file : scenarioFiles(args.only)) {
      const auto scenario = sim::loadScenario(file);
      for (int k = 0; k < args.trials; ++k) {
        std::vector<sim::RunResult> results;
        const sim::Scenario trial = withTrial(scenario, args.first_trial + k);
        for (size_t i = 0; i < contenders.size(); ++i) {
          if (!args.navigator.empty() && contenders[i].key != args.navigator) {
            results.emplace_back();
            continue;
          }
          sim::RunOptions o;  // outputs of trial 0 only
          if (k == 0) o.output_dir = args.out + "/" + scenario.name + "/" + contenders[i].key;
          const auto r = sim::runScenario(trial, contenders[i].factory, navigation::withLocalizer(o, localizer, trial));
          tallies[i].add(r);
          const std::string line = row(r, scenario);
          if (k == 0) rows.push_back(line);
          if (k == 0 && r.localization.used) loc_rows.push_back(localizationRow(r, scenario));
          std::printf("trial %d %s", k, line.c_str());
          std::fflush(stdout);
          results.push_back(r);
        }
        const sim::RunResult& ref = results[1];  // MRPT reactive + PlannerSimple2D
        for (size_t i = 0; i < results.size(); ++i)
          if (ref.arrived() && results[i].arrived()) time_ratios[i].sum += results[i].time_s / ref.time_s, ++time_ratios[i].n;
      }
    }
    if (args.docs && args.only.empty() && args.navigator.empty() && args.first_trial == 0)
      common::replaceMarkedSection(std::string(SLAMNAV_SOURCE_DIR) + "/docs/benchmarks.md", "navigation",
                                   table(rows, loc_rows, contenders, tallies, time_ratios, args.trials));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_navigation: %s\n", e.what());
    return 1;
  }
}
