// The input of map building: a 2D range scan and the optimised pose of the
// robot base when it was taken. The scan carries its own T_base_sensor
// (CObservation2DRangeScan::sensorPose), so the scan sits at T_map_base * T_base_sensor.
#pragma once

#include <memory>
#include <vector>

#include "slamnav/common/Pose2.h"

namespace mrpt::obs {
class CObservation2DRangeScan;
}

namespace slamnav::mapping {

struct PosedScan {
  common::Pose2 T_map_base;
  std::shared_ptr<mrpt::obs::CObservation2DRangeScan> scan;
};

}  // namespace slamnav::mapping
