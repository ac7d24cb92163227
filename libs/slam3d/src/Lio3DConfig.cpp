#include "slamnav/slam3d/Lio3DConfig.h"

#include "slamnav/config/Loader.h"

namespace slamnav::slam3d {

Lio3DConfig loadLio3DConfig(config::Loader& loader) {
  Lio3DConfig c;
  c.lio = loader.load<Lio3DParams>("lio3d");
  c.preprocess = loader.load<odometry3d::Preprocess3DParams>("preprocess3d");
  c.odometry = loader.load<odometry3d::LidarOdometry3DParams>("odometry3d");
  c.odometry.matcher = loader.load<odometry3d::Matcher3DParams>("matcher3d");
  c.odometry.local_map = loader.load<odometry3d::LocalMap3DParams>("local_map3d");
  odometry3d::Matcher3DParams loop_defaults;
  loop_defaults.method = "hybrid";
  loop_defaults.max_iterations = 50;
  loop_defaults.max_correspondence_m = 1.5;
  loop_defaults.max_correction_m = 10.0;
  loop_defaults.max_correction_deg = 30.0;
  c.loop_matcher = loader.load<odometry3d::Matcher3DParams>("loop_matcher3d", loop_defaults);
  c.wheel = loader.load<Wheel3DParams>("wheel3d");
  c.keyframes = loader.load<Keyframe3DParams>("keyframes3d");
  c.gnss = loader.load<Gnss3DParams>("gnss3d");
  c.loop = loader.load<Loop3DParams>("loop3d");
  c.imu = loader.load<imu::ImuParams>("imu");
  c.imu_noise = loader.load<imu::ImuNoiseParams>("imu_noise");
  c.imu_static = loader.load<imu::StaticInitParams>("imu_static");
  c.incremental = loader.load<backend::IncrementalParams>("incremental3d");
  return c;
}

}  // namespace slamnav::slam3d
