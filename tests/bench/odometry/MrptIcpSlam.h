// The peer for whole sequences: mrpt::slam::CMetricMapBuilderICP (what the
// icp-slam app runs) configured from MRPT's icp-slam_demo_LM.ini.
#pragma once

#include <optional>
#include <vector>

#include "slamnav/common/Pose2.h"

namespace slamnav::bench {

class MrptIcpSlam {
 public:
  MrptIcpSlam();
  ~MrptIcpSlam();
  /// One scan (ranges over 180 deg, max_range_m = no echo) and the odometry increment since the last one.
  common::Pose2 process(const std::vector<float>& ranges_m, double max_range_m, double stamp_s,
                        const std::optional<common::Pose2>& odom_increment);

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace slamnav::bench
