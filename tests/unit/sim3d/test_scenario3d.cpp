// 3D scenarios load strictly: every shipped scenarios/3d-*.ini loads and lists
// every key; misspelt keys, malformed groups and bad segments are
// ConfigErrors naming file, [section] and key.
#include <gtest/gtest.h>

#include <filesystem>

#include "slamnav/common/Error.h"
#include "slamnav/config/Loader.h"
#include "slamnav/sim3d/Scenario3D.h"
#include "slamnav/sim3d/World.h"

using namespace slamnav;

namespace {
std::string errorOf(const std::string& text) {
  try {
    config::Loader loader(config::IniFile::fromString(text, "bad.ini"));
    sim3d::loadScenario3D(loader);
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "";
}
bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

double distanceToFootprint(const Eigen::Vector2d& q, const sim3d::Box& b) {
  const Eigen::Vector2d d = q - b.center_m;
  const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
  const Eigen::Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  const Eigen::Vector2d out = (local.cwiseAbs() - b.half_size_m).cwiseMax(0.0);
  return out.norm();
}

std::vector<std::string> shipped() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SLAMNAV_SOURCE_DIR) + "/scenarios"))
    if (sim3d::isScenario3DFile(e.path().string())) out.push_back(e.path().string());
  return out;
}
}  // namespace

TEST(Scenario3D, EveryShippedScenarioLoadsAndListsEveryKey) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SLAMNAV_SOURCE_DIR) + "/scenarios")) {
    if (!sim3d::isScenario3DFile(e.path().string())) continue;
    SCOPED_TRACE(e.path().string());
    config::Loader loader(config::IniFile::load(e.path().string()));
    const sim3d::Scenario3D s = sim3d::loadScenario3D(loader);
    EXPECT_FALSE(s.scenario.description.empty());
    for (const auto& sec : loader.effective().sections())
      for (const auto& entry : sec.entries)
        EXPECT_TRUE(loader.ini().value(sec.name, entry.key).has_value()) << "lacks [" << sec.name << "] " << entry.key;
    ++n;
  }
  EXPECT_EQ(n, 4);
}

// The car (2 m wide) never drives through a shape of its world, clutter included.
TEST(Scenario3D, ShippedPathsStayClearOfEveryShape) {
  for (const auto& f : shipped()) {
    SCOPED_TRACE(f);
    const auto s = sim3d::loadScenario3D(f);
    const sim3d::Trajectory traj(s.trajectory);
    const auto path = traj.pathSamples(0.5);
    const sim3d::World w = sim3d::buildWorld(s.world, s.scenario.seed, traj.pathSamples(1.0));
    double closest = 1e9;
    Eigen::Vector2d where = Eigen::Vector2d::Zero(), what = where;
    auto keep = [&](double d, const Eigen::Vector2d& q, const Eigen::Vector2d& c) {
      if (d < closest) closest = d, where = q, what = c;
    };
    for (const auto& q : path) {
      for (const auto& b : w.boxes())
        if (b.z_min_m < 2.5) keep(distanceToFootprint(q, b), q, b.center_m);  // overhead slabs are no obstacle
      for (const auto& c : w.cylinders()) keep((q - c.center_m).norm() - c.radius_m, q, c.center_m);
    }
    EXPECT_GT(closest, 1.2) << "path at " << where.transpose() << ", shape at " << what.transpose();
  }
}

TEST(Scenario3D, DefaultsAloneLoad) {
  EXPECT_EQ(errorOf(""), "");
}

TEST(Scenario3D, BadKeysAndValuesAreTypedErrorsNamingTheKey) {
  auto e = errorOf("[lidar]\nrange_nosie_m = 0.02\n");
  EXPECT_TRUE(has(e, "[lidar] range_nosie_m") && has(e, "did you mean 'range_noise_m'")) << e;
  e = errorOf("[world]\nboxes = 1 2 3\n");
  EXPECT_TRUE(has(e, "[world] boxes") && has(e, "groups of 7")) << e;
  e = errorOf("[trajectory]\nsegments = straight 10; loop 3\n");
  EXPECT_TRUE(has(e, "[trajectory] segments") && has(e, "unknown kind 'loop'")) << e;
  e = errorOf("[imu]\nrate_hz = 5\n");
  EXPECT_TRUE(has(e, "[imu] rate_hz")) << e;
  e = errorOf("[gps]\norigin = 32 118\n");
  EXPECT_TRUE(has(e, "[gps] origin")) << e;
  e = errorOf("[lidar]\npose_on_base = 0 0 1.8\n");
  EXPECT_TRUE(has(e, "[lidar] pose_on_base")) << e;
  e = errorOf("[camera]\nrate_hz = 5\n");
  EXPECT_TRUE(has(e, "camera")) << e;
  EXPECT_THROW(sim3d::loadScenario3D("/nonexistent/3d-x.ini"), common::ConfigError);
}

TEST(Scenario3D, FileNamesSelectThisLoader) {
  EXPECT_TRUE(sim3d::isScenario3DFile("/a/scenarios/3d-campus.ini"));
  EXPECT_FALSE(sim3d::isScenario3DFile("/a/scenarios/open_space.ini"));
}
