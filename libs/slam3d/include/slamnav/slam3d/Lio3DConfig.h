// Every parameter of the 3D lidar-inertial pipeline, one struct per
// component, each read strictly from its own INI section (ini/lio-3d.ini).
#pragma once

#include "slamnav/backend/IncrementalOptimizer.h"
#include "slamnav/imu/ImuParams.h"
#include "slamnav/imu/StaticInitializer.h"
#include "slamnav/odometry3d/LidarOdometry3D.h"
#include "slamnav/odometry3d/Preprocess3D.h"
#include "slamnav/slam3d/Lio3DParams.h"

namespace slamnav::config {
class Loader;
}

namespace slamnav::slam3d {

struct Lio3DConfig {
  Lio3DParams lio;                              ///< [lio3d]
  odometry3d::Preprocess3DParams preprocess;    ///< [preprocess3d]
  odometry3d::LidarOdometry3DParams odometry;   ///< [odometry3d] + [matcher3d] + [local_map3d]
  odometry3d::Matcher3DParams loop_matcher;     ///< [loop_matcher3d] verification against keyframe submaps
  Wheel3DParams wheel;                          ///< [wheel3d]
  Keyframe3DParams keyframes;                   ///< [keyframes3d]
  Gnss3DParams gnss;                            ///< [gnss3d]
  Loop3DParams loop;                            ///< [loop3d]
  imu::ImuParams imu;                           ///< [imu] local gravity, largest sample gap
  imu::ImuNoiseParams imu_noise;                ///< [imu_noise]
  imu::StaticInitParams imu_static;             ///< [imu_static]
  backend::IncrementalParams incremental;       ///< [incremental3d]
};

/// Read every section of the pipeline (defaults for absent ones).
Lio3DConfig loadLio3DConfig(config::Loader& loader);

}  // namespace slamnav::slam3d
