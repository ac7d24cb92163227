// The 2D lidar pipeline as a MapSession: picks the scans of one label, tracks
// the wheel odometry between them, feeds Slam2D and writes its outputs.
#pragma once

#include <memory>
#include <vector>

#include "slamnav/slam/MapSession.h"
#include "slamnav/slam/Slam2D.h"
#include "slamnav/slam/WheelOdometryTracker.h"

namespace mrpt::obs {
class CObservation2DRangeScan;
}

namespace slamnav::slam {

class Slam2DSession : public MapSession {
 public:
  Slam2DSession(const MapConfig& cfg, std::string out_dir);
  void add(const io::Measurement& m) override;
  std::size_t frames() const override { return slam_.stats().scans; }
  common::Json finish(const RunInfo& info) override;
  std::string summary() const override;

 private:
  common::Json report(const RunInfo& info) const;

  mapping::MappingConfig mapping_;
  std::string out_dir_, scan_label_;
  Slam2D slam_;
  WheelOdometryTracker wheel_;
  std::vector<std::shared_ptr<mrpt::obs::CObservation2DRangeScan>> keyframe_scans_;
  double seconds_ = 0;
};

}  // namespace slamnav::slam
