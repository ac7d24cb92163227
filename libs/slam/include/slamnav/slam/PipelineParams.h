// [pipeline]: which SLAM pipeline `slamnav map` runs and on which sensor.
#pragma once

#include <string>

#include "slamnav/config/Field.h"

namespace slamnav::slam {

struct PipelineParams {
  std::string type = "lidar2d";
  std::string scan_label;  ///< lidar2d: "" = the first 2D-scan label of the log (lio3d: [lio3d] cloud_label)

  template <class V>
  void visit(V& v) {
    v.field("type", type, "the SLAM pipeline: lidar2d (2D lidar) or lio3d (3D lidar-inertial)", config::Choices{{"lidar2d", "lio3d"}});
    v.field("scan_label", scan_label, "sensor label of the scans to map (empty: the first 2D scan label)");
  }
  void validate() const {}
};

}  // namespace slamnav::slam
