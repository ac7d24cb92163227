// Our Localizer in the 2D simulator (RunOptions::localizer): reads only what a
// robot has (the simulated scan and the drifting odometry) and reports pose,
// confidence and state; the start pose is given or, with the scenario's
// [localization] initial_pose = unknown, found by global relocalization.
#pragma once

#include "slamnav/navigation/LocalizerParams.h"
#include "slamnav/sim/ScenarioRunner.h"

namespace slamnav::navigation {

/// A fresh localizer for one run of `scenario` (the prior map is the run's world map).
sim::Localizer simLocalizer(const LocalizerParams& params, const sim::Scenario& scenario);

/// RunOptions with our localizer plugged in when the scenario asks for pose_source = localization.
sim::RunOptions withLocalizer(sim::RunOptions options, const LocalizerParams& params, const sim::Scenario& scenario);

}  // namespace slamnav::navigation
