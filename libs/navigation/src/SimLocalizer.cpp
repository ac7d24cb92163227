#include "slamnav/navigation/SimLocalizer.h"

#include <mrpt/obs/CObservation2DRangeScan.h>

#include "slamnav/navigation/Localizer.h"
#include "slamnav/odometry/ScanConversion.h"
#include "slamnav/odometry/ScanPreprocessor.h"
#include "slamnav/planning/MrptGridAdapter.h"
#include "slamnav/sim/ScenarioRunner.h"

namespace slamnav::navigation {

namespace {

struct SimLocalizerState {
  LocalizerParams params;
  std::string prior_map_path;  ///< the scenario's map: what the robot was given, not the simulated world
  common::Pose2 T_map_start;
  bool start_known = true;
  std::unique_ptr<Localizer> localizer;

  sim::LocalizationReport operator()(sim::Simulator& sim) {
    const common::Pose2 odo = sim.robot().T_odom_base();
    if (!localizer) {
      // The prior map, not sim.world(): the simulated world may hold unmapped clutter ([unmapped]).
      const sim::WorldMap prior = prior_map_path.empty() ? sim.world() : sim::WorldMap::load(prior_map_path);
      auto map = std::make_shared<const LocalizationMap>(planning::fromMrpt(prior.grid()), params);
      localizer = std::make_unique<Localizer>(std::move(map), params);
      if (start_known) localizer->setPose(T_map_start, odo);
      else localizer->setUnknown(odo);
    }
    odometry::PreprocessParams pp;
    pp.min_range_m = params.scan_min_range_m;
    pp.max_range_m = params.scan_max_range_m;
    pp.voxel_size_m = params.scan_voxel_m;
    const odometry::Points2 points = odometry::preprocessScan(odometry::toPolarScan(*sim.scan()), pp);
    const LocalizationEstimate e = localizer->update(sim.stamp(), odo, points);
    sim::LocalizationReport r;
    r.T_map_base = e.T_map_base;
    r.confidence = e.confidence;
    r.valid = e.valid();
    r.state = toString(e.state);
    r.lost_event = e.became_lost;
    r.relocalized = e.relocalized;
    if (e.relocalization && !e.relocalization->ok()) r.relocalization_failure = toString(e.relocalization->status);
    return r;
  }
};

}  // namespace

sim::Localizer simLocalizer(const LocalizerParams& params, const sim::Scenario& scenario) {
  auto state = std::make_shared<SimLocalizerState>();
  state->params = params;
  state->prior_map_path = scenario.map_path;
  state->T_map_start = scenario.T_world_start();
  state->start_known = scenario.localization.initial_pose == "known";
  return [state](sim::Simulator& sim) { return (*state)(sim); };
}

sim::RunOptions withLocalizer(sim::RunOptions options, const LocalizerParams& params, const sim::Scenario& scenario) {
  if (scenario.scenario.pose_source == "localization") options.localizer = simLocalizer(params, scenario);
  return options;
}

}  // namespace slamnav::navigation
