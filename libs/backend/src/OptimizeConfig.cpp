#include "slamnav/backend/OptimizeConfig.h"

#include "slamnav/config/Loader.h"

namespace slamnav::backend {

OptimizeConfig loadOptimizeConfig(config::Loader& loader) {
  OptimizeConfig c;
  c.input = loader.load<GraphReadParams>("input");
  c.initialization = loader.load<InitParams>("initialization");
  c.robust = loader.load<RobustParams>("robust");
  c.optimizer = loader.load<OptimizerParams>("optimizer");
  loader.finish();
  return c;
}

}  // namespace slamnav::backend
