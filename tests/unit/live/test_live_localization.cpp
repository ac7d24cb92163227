// LiveLocalization as the live run feeds it: simulated scans of the office
// world and odometry measurements in time order. It tracks from the given
// pose, answers "pose now" with the odometry since the last scan (and the
// odometry's velocity over the stream latency), re-anchors when odometry
// starts after the first scan, and writes its outputs.
#include <gtest/gtest.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>

#include <filesystem>
#include <fstream>

#include "slamnav/live/Goals.h"
#include "slamnav/live/LiveLocalization.h"
#include "slamnav/sim/Lidar.h"
#include "slamnav/sim/WorldMap.h"

using namespace slamnav;
using namespace slamnav::live;
namespace fs = std::filesystem;

namespace {
struct World {
  std::shared_ptr<const sim::WorldMap> map = loadPriorMap(std::string(SLAMNAV_SOURCE_DIR) + "/maps/worlds/office.yaml");
  sim::Lidar lidar{sim::LidarParams{}};

  io::Measurement scan(const common::Pose2& T, double t) {
    io::Measurement m;
    m.kind = io::SensorKind::Scan2D;
    m.label = "LIDAR";
    m.stamp_s = t;
    m.obs = lidar.scan(*map, T, {}, t);
    return m;
  }
  static io::Measurement odometry(const common::Pose2& T, double t, std::optional<double> v = std::nullopt) {
    auto o = std::make_shared<mrpt::obs::CObservationOdometry>();
    o->odometry = mrpt::poses::CPose2D(T.x, T.y, T.yaw);
    o->timestamp = mrpt::Clock::fromDouble(t);
    if (v) o->hasVelocities = true, o->velocityLocal = mrpt::math::TTwist2D(*v, 0, 0);
    io::Measurement m;
    m.kind = io::SensorKind::WheelOdometry;
    m.label = "ODOM";
    m.stamp_s = t;
    m.obs = o;
    m.odometry = T;
    return m;
  }
};
std::string outDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}
}  // namespace

TEST(LiveLocalization, TracksADriveAndBridgesTheOdometrySinceTheLastScan) {
  World w;
  const std::string out = outDir("live_loc_unit");
  LocalizationOptions o;
  o.initial_pose = common::Pose2(3, 4, M_PI / 2);
  LiveLocalization loc(w.map, navigation::LocalizerParams{}, o, out);
  EXPECT_FALSE(loc.poseNow());
  // Drive north at 0.5 m/s for 4 s; the odometry frame is offset and drifts 2 % long.
  const common::Pose2 T_odom_world(10, -5, 0.3);
  double t = 1000;
  common::Pose2 truth(3, 4, M_PI / 2);
  for (int i = 0; i < 40; ++i, t += 0.1) {
    truth = common::Pose2(3, 4 + 0.05 * i, M_PI / 2);
    const common::Pose2 odo = T_odom_world * common::Pose2(3, 4 + 0.051 * i, M_PI / 2);
    loc.add(World::odometry(odo, t, 0.5));
    loc.add(w.scan(truth, t));
  }
  ASSERT_TRUE(loc.last());
  EXPECT_TRUE(loc.last()->valid());
  const auto now = loc.poseNow();
  ASSERT_TRUE(now);
  EXPECT_NEAR(now->x, truth.x, 0.05);
  EXPECT_NEAR(now->y, truth.y, 0.05);
  // 0.2 m more odometry after the last scan moves "pose now" by 0.2 m along the heading.
  loc.add(World::odometry(T_odom_world * common::Pose2(3, 4 + 0.051 * 39 + 0.2, M_PI / 2), t, 0.5));
  EXPECT_NEAR(loc.poseNow()->y - now->y, 0.2, 1e-6);
  // 0.1 s later on the devices' clock at 0.5 m/s: 0.05 m further; a stale clock is not extrapolated.
  EXPECT_NEAR(loc.poseNow(t + 0.1)->y - loc.poseNow()->y, 0.05, 1e-6);
  EXPECT_NEAR(loc.poseNow(t + 100)->y, loc.poseNow()->y, 1e-12);
  // The last scan's returns are handed on as obstacles.
  EXPECT_FALSE(loc.obstaclesNow().empty());
  const common::Json j = loc.finish({"live", "live", "end", true, 4.0});
  EXPECT_NE(j.dump().find("\"scans\": 40"), std::string::npos) << j.dump();
  for (const char* f : {"trajectory.tum", "localization.csv", "report.json"}) EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
}

TEST(LiveLocalization, OdometryStartingAfterTheFirstScanIsReanchored) {
  World w;
  LocalizationOptions o;
  o.initial_pose = common::Pose2(3, 4, 0);
  LiveLocalization loc(w.map, navigation::LocalizerParams{}, o, outDir("live_loc_anchor"));
  loc.add(w.scan(common::Pose2(3, 4, 0), 10.0));  // no odometry yet
  // The odometry frame starts far from the map frame: no jump of "pose now".
  loc.add(World::odometry(common::Pose2(50, 60, 1.0), 10.05));
  ASSERT_TRUE(loc.poseNow());
  EXPECT_NEAR(loc.poseNow()->x, 3, 0.05);
  EXPECT_NEAR(loc.poseNow()->y, 4, 0.05);
  loc.add(w.scan(common::Pose2(3, 4, 0), 10.1));
  EXPECT_TRUE(loc.last()->valid());
  EXPECT_NEAR(loc.last()->T_map_base.x, 3, 0.05);
  EXPECT_EQ(loc.stats().without_odometry, 1u);
}
