// Test/benchmark helper: a minimal reader of CARMEN FLASER lines (gzipped or
// plain) and TUM ground truth. The product's reader lives in libs/io; this one
// only exists so the odometry tests depend on nothing but the data.
#pragma once

#include <zlib.h>

#include <Eigen/Geometry>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "slamnav/odometry/Scan.h"

namespace slamnav::odometry::test {

struct CarmenScan {
  std::vector<float> ranges_m;
  common::Pose2 T_odom_base;  ///< the line's odom_x odom_y odom_theta
  double stamp_s = 0;         ///< ipc_timestamp
};

/// The first `max_scans` FLASER records (0 = all), 180 deg field of view.
inline std::vector<CarmenScan> readFlaser(const std::string& path, std::size_t max_scans = 0) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) throw std::runtime_error("cannot open " + path);
  std::vector<CarmenScan> out;
  std::string line;
  char buf[1 << 14];
  while (gzgets(f, buf, sizeof(buf))) {
    line = buf;
    if (line.rfind("FLASER ", 0) != 0) continue;
    std::istringstream is(line.substr(7));
    std::size_t n = 0;
    is >> n;
    CarmenScan s;
    s.ranges_m.resize(n);
    for (auto& r : s.ranges_m) is >> r;
    double x, y, th, ox, oy, oth;
    is >> x >> y >> th >> ox >> oy >> oth >> s.stamp_s;
    if (!is) throw std::runtime_error("bad FLASER record in " + path);
    s.T_odom_base = common::Pose2(ox, oy, oth);
    out.push_back(std::move(s));
    if (max_scans && out.size() >= max_scans) break;
  }
  gzclose(f);
  return out;
}

inline PolarScan toPolar(const CarmenScan& s) {
  PolarScan p;
  p.ranges_m = s.ranges_m;
  p.angles_rad = evenBearings(s.ranges_m.size(), M_PI);
  p.stamp_s = s.stamp_s;
  return p;
}

/// TUM file: stamp -> planar pose.
inline std::map<double, common::Pose2> readTum(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot open " + path);
  std::map<double, common::Pose2> out;
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream is(line);
    double t, x, y, z, qx, qy, qz, qw;
    if (is >> t >> x >> y >> z >> qx >> qy >> qz >> qw) out[t] = common::Pose2(x, y, 2 * std::atan2(qz, qw));
  }
  return out;
}

/// RMSE of position after the best planar rigid alignment of `est` onto `gt` (Umeyama, no scale).
inline double ateRmse(const std::vector<common::Pose2>& est, const std::vector<common::Pose2>& gt) {
  const std::size_t n = est.size();
  Eigen::Vector2d me = Eigen::Vector2d::Zero(), mg = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    me += est[i].translation();
    mg += gt[i].translation();
  }
  me /= double(n);
  mg /= double(n);
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = est[i].translation() - me, b = gt[i].translation() - mg;
    sxx += a.x() * b.x() + a.y() * b.y();
    sxy += a.x() * b.y() - a.y() * b.x();
  }
  const double th = std::atan2(sxy, sxx);
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(th).toRotationMatrix();
  double se = 0;
  for (std::size_t i = 0; i < n; ++i)
    se += (R * (est[i].translation() - me) + mg - gt[i].translation()).squaredNorm();
  return std::sqrt(se / double(n));
}

struct Rpe {
  double translation_m = 0, rotation_rad = 0;  ///< RMS over all pairs i, i+k
};

/// Relative pose error over `k` steps, RMS.
inline Rpe rpe(const std::vector<common::Pose2>& est, const std::vector<common::Pose2>& gt, std::size_t k) {
  double st = 0, sr = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i + k < est.size(); ++i, ++n) {
    const common::Pose2 d = common::between(common::between(gt[i], gt[i + k]), common::between(est[i], est[i + k]));
    st += d.x * d.x + d.y * d.y;
    sr += d.yaw * d.yaw;
  }
  return n ? Rpe{std::sqrt(st / double(n)), std::sqrt(sr / double(n))} : Rpe{};
}

}  // namespace slamnav::odometry::test
