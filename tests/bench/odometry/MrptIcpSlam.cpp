#include "MrptIcpSlam.h"

#include <algorithm>
#include <mrpt/config/CConfigFile.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose3DPDF.h>
#include <mrpt/slam/CMetricMapBuilderICP.h>

namespace slamnav::bench {

struct MrptIcpSlam::Impl {
  mrpt::slam::CMetricMapBuilderICP builder;
  double last_stamp_s = -1e300;
};

MrptIcpSlam::MrptIcpSlam() : impl_(new Impl) {
  const mrpt::config::CConfigFile cfg("/usr/share/mrpt/config_files/icp-slam/icp-slam_demo_LM.ini");
  impl_->builder.ICP_options.loadFromConfigFile(cfg, "MappingApplication");
  impl_->builder.ICP_params.loadFromConfigFile(cfg, "ICP");
  impl_->builder.setVerbosityLevel(mrpt::system::LVL_ERROR);
  impl_->builder.initialize();
}

MrptIcpSlam::~MrptIcpSlam() { delete impl_; }

common::Pose2 MrptIcpSlam::process(const std::vector<float>& ranges_m, double max_range_m, double stamp_s,
                                   const std::optional<common::Pose2>& odom_increment) {
  auto scan = mrpt::obs::CObservation2DRangeScan::Create();
  scan->aperture = M_PI;
  scan->rightToLeft = true;
  scan->maxRange = float(max_range_m);
  scan->resizeScan(ranges_m.size());
  for (std::size_t i = 0; i < ranges_m.size(); ++i) {
    scan->setScanRange(i, ranges_m[i]);
    scan->setScanRangeValidity(i, ranges_m[i] > 0.1f && ranges_m[i] < max_range_m);
  }
  // Some logs (radish Intel) have stamps going backwards; MRPT's pose
  // extrapolator warns on every one, so keep them increasing.
  impl_->last_stamp_s = std::max(stamp_s, impl_->last_stamp_s + 1e-3);
  scan->timestamp = mrpt::Clock::fromDouble(impl_->last_stamp_s);
  mrpt::obs::CSensoryFrame sf;
  sf.insert(scan);
  mrpt::obs::CActionCollection acts;
  if (odom_increment) {
    mrpt::obs::CActionRobotMovement2D mv;
    mrpt::obs::CActionRobotMovement2D::TMotionModelOptions opts;
    mv.computeFromOdometry(mrpt::poses::CPose2D(odom_increment->x, odom_increment->y, odom_increment->yaw), opts);
    mv.timestamp = scan->timestamp;
    acts.insert(mv);
  }
  impl_->builder.processActionObservation(acts, sf);
  const auto p = impl_->builder.getCurrentPoseEstimation()->getMeanVal();
  return common::Pose2(p.x(), p.y(), p.yaw());
}

}  // namespace slamnav::bench
