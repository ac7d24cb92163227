// Everything `slamnav optimize` reads from its INI (ini/optimize.ini), strictly.
#pragma once

#include "slamnav/backend/GraphFileIo.h"
#include "slamnav/backend/OptimizerParams.h"
#include "slamnav/backend/PoseGraphSolver.h"
#include "slamnav/backend/RobustParams.h"

namespace slamnav::config {
class Loader;
}

namespace slamnav::backend {

struct OptimizeConfig {
  GraphReadParams input;        ///< [input]
  InitParams initialization;    ///< [initialization]
  RobustParams robust;          ///< [robust]
  OptimizerParams optimizer;    ///< [optimizer]
};

/// Loads every section and calls loader.finish() (unknown sections are errors).
OptimizeConfig loadOptimizeConfig(config::Loader& loader);

}  // namespace slamnav::backend
