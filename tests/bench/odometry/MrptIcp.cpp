#include "MrptIcp.h"

#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/poses/CPosePDF.h>
#include <mrpt/slam/CICP.h>

namespace slamnav::bench {

namespace {
mrpt::maps::CSimplePointsMap toMap(const odometry::Points2& pts) {
  mrpt::maps::CSimplePointsMap m;
  m.reserve(pts.size());
  for (const auto& p : pts) m.insertPoint(float(p.x()), float(p.y()), 0.f);
  return m;
}
}  // namespace

PeerResult mrptIcp(const odometry::Points2& source, const odometry::Points2& target, const common::Pose2& guess,
                   const std::string& algorithm) {
  mrpt::slam::CICP icp;
  // The [ICP] section of MRPT's icp-slam_demo_LM.ini, except the decimation:
  // 1 (every point) for the accuracy of a single pair.
  icp.options.ICP_algorithm = algorithm == "lm" ? mrpt::slam::icpLevenbergMarquardt : mrpt::slam::icpClassic;
  icp.options.maxIterations = 80;
  icp.options.minAbsStep_trans = 1e-6;
  icp.options.minAbsStep_rot = 1e-6;
  icp.options.thresholdDist = 0.3;
  icp.options.thresholdAng = 5.0 * M_PI / 180.0;
  icp.options.ALFA = 0.8;
  icp.options.smallestThresholdDist = 0.05;
  icp.options.corresponding_points_decimation = 1;
  const auto m1 = toMap(target), m2 = toMap(source);
  mrpt::slam::CICP::TReturnInfo info;
  const auto pdf = icp.Align(&m1, &m2, mrpt::poses::CPose2D(guess.x, guess.y, guess.yaw), info);
  const auto mean = pdf->getMeanVal();
  return {common::Pose2(mean.x(), mean.y(), mean.phi()), info.goodness, int(info.nIterations)};
}

}  // namespace slamnav::bench
