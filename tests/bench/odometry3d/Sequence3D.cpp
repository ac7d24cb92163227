#include "Sequence3D.h"

#include <cmath>
#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "SyntheticScene3.h"
#include "VelodyneLog.h"
#include "slamnav/odometry3d/Deskew.h"

namespace slamnav::bench {

using namespace odometry3d;

Sequence3D rayCastYard(int laps, double speed_mps) {
  Sequence3D s;
  s.name = "raycast-yard";
  std::ostringstream src;
  src << "ray-cast VLP-16, " << laps << " laps of a 12 x 9 m ellipse at " << speed_mps << " m/s";
  s.source = src.str();
  const test::BoxWorld world;
  const double a = 12, b = 9, perimeter = M_PI * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b)));
  const int n = int(laps * perimeter / (speed_mps * 0.1));
  auto truth = [&](double t) {
    const double th = 2 * M_PI * speed_mps * t / perimeter;
    const Eigen::Vector2d p(a * std::cos(th), b * std::sin(th)), v(-a * std::sin(th), b * std::cos(th));
    return test::pose(p.x(), p.y(), 1.8, 1.0 * std::sin(3 * th), 0.8 * std::cos(2 * th),
                      std::atan2(v.y(), v.x()) * 180 / M_PI);
  };
  for (int k = 0; k < n; ++k) {
    const double stamp = 0.1 * (k + 1);
    const Eigen::Isometry3d T = truth(stamp);
    const auto motion = [&](double dt) { return T.inverse() * truth(stamp + dt); };
    Cloud3 c = test::scanVlp16(world, T, motion, 1800, 0.01f, unsigned(k + 1));
    c.stamp_s = stamp;
    s.sweeps.push_back(std::move(c));
    s.T_world_base.push_back(T);
  }
  return s;
}

namespace {
std::map<double, Eigen::Isometry3d> readTum(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::map<double, Eigen::Isometry3d> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    double t, x, y, z, qx, qy, qz, qw;
    if (!(ss >> t >> x >> y >> z >> qx >> qy >> qz >> qw)) throw std::runtime_error(path + ": bad line: " + line);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
    T.translation() = Eigen::Vector3d(x, y, z);
    out[t] = T;
  }
  return out;
}
}  // namespace

Sequence3D velodyneRawlog(const std::string& name, const std::string& path, const std::string& tum, std::size_t max) {
  Sequence3D s;
  s.name = name;
  s.source = path;
  const auto sweeps = test::readVelodyneSweeps(path, max);
  const auto gt = tum.empty() ? std::map<double, Eigen::Isometry3d>{} : readTum(tum);
  for (const auto& sw : sweeps) {
    Cloud3 c = transformCloud(sw.cloud, sw.T_base_sensor);
    if (!gt.empty()) {
      auto it = gt.lower_bound(c.stamp_s);
      if (it == gt.end()) --it;
      if (it != gt.begin() && std::abs(std::prev(it)->first - c.stamp_s) < std::abs(it->first - c.stamp_s)) --it;
      if (std::abs(it->first - c.stamp_s) > 0.05) continue;  // no truth near this sweep
      s.T_world_base.push_back(it->second);
    }
    s.sweeps.push_back(std::move(c));
  }
  if (!s.sweeps.empty() && s.sweeps[0].hasTime()) {
    const auto& t = s.sweeps[0].time_s;
    const auto [lo, hi] = std::minmax_element(t.begin(), t.end());
    std::cerr << name << ": per-point time of the first sweep " << *lo << " .. " << *hi << " s, "
              << s.sweeps[0].size() << " points\n";
  }
  return s;
}

}  // namespace slamnav::bench
