// Streams a run into a rawlog (observations only): per step the scan, the
// noisy odometry (CObservationOdometry) and the ground truth
// (CObservationRobotPose, label GROUND_TRUTH). Written to a temporary file and
// renamed on commit(), so a crash never leaves a half rawlog under the name.
#pragma once

#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include <memory>
#include <string>

#include "slamnav/sim/Simulator.h"

namespace slamnav::sim {

class RunRecorder {
 public:
  explicit RunRecorder(std::string path);
  ~RunRecorder();
  void record(Simulator& sim);
  void commit();

 private:
  std::string path_, tmp_;
  std::unique_ptr<mrpt::io::CFileGZOutputStream> out_;
};

}  // namespace slamnav::sim
