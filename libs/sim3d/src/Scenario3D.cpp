#include "slamnav/sim3d/Scenario3D.h"

#include <filesystem>

#include "slamnav/config/Loader.h"

namespace slamnav::sim3d {

Scenario3D loadScenario3D(config::Loader& loader) {
  Scenario3D s;
  s.file = loader.ini().name();
  s.name = std::filesystem::path(s.file).stem().string();
  s.scenario = loader.load<ScenarioInfoParams>("scenario");
  s.world = loader.load<WorldParams>("world");
  s.trajectory = loader.load<TrajectoryParams>("trajectory");
  s.lidar = loader.load<LidarParams>("lidar");
  s.imu = loader.load<ImuSimParams>("imu");
  s.gps = loader.load<GpsParams>("gps");
  s.odometry = loader.load<OdometrySimParams>("odometry");
  loader.finish();
  s.effective = loader.effective();
  return s;
}

Scenario3D loadScenario3D(const std::string& path) {
  config::Loader loader(config::IniFile::load(path));
  return loadScenario3D(loader);
}

bool isScenario3DFile(const std::string& path) {
  return std::filesystem::path(path).filename().string().rfind("3d-", 0) == 0;
}

}  // namespace slamnav::sim3d
