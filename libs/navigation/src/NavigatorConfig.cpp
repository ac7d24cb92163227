#include "slamnav/config/Loader.h"
#include "slamnav/navigation/NavigatorParams.h"

namespace slamnav::navigation {

NavigatorConfig loadNavigatorConfig(config::Loader& loader) {
  NavigatorConfig c;
  c.navigator = loader.load<NavigatorParams>("navigator");
  c.inflation = loader.load<planning::InflationParams>("inflation");
  c.dynamic_layer = loader.load<planning::DynamicLayerParams>("dynamic_layer");
  c.astar = loader.load<planning::AStarParams>("astar");
  c.smoother = loader.load<planning::PathSmootherParams>("smoother");
  c.dwa = loader.load<control::DwaParams>("dwa");
  c.critics = loader.load<control::CriticParams>("critics");
  c.oscillation = loader.load<control::OscillationParams>("oscillation");
  c.progress = loader.load<control::ProgressCheckerParams>("progress");
  c.rotate_recovery = loader.load<control::RotateRecoveryParams>("rotate_recovery");
  c.backup_recovery = loader.load<control::BackUpRecoveryParams>("backup_recovery");
  c.localizer = loader.load<LocalizerParams>("localizer");
  loader.finish();
  return c;
}

}  // namespace slamnav::navigation
