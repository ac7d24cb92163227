// Which CARMEN ray convention matches the published ground truth? Scans placed
// with the ground-truth poses must form a consistent map: the median distance
// from each point of scan k+5 to its nearest neighbour in scan k is smallest
// for the right beam directions. We deliver CARMEN's own (-90 + i deg), and
// check it beats the symmetric MRPT reading (-89.5 + i) and the naive one
// (180 deg aperture: -90 + i * 180/179) on two real logs.
#include <gtest/gtest.h>

#include <mrpt/obs/CObservation2DRangeScan.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <unordered_map>

#include "slamnav/io/MeasurementStream.h"

using namespace slamnav;

namespace {
const std::string kShared = SLAMNAV_SHARED_DATASETS;
constexpr double kDeg = M_PI / 180.0;
constexpr double kCell = 0.25, kMaxRange = 15.0;

struct Scan {
  common::Pose2 T_world_base;
  std::vector<double> angles, ranges;  ///< ray directions in the base frame, as we deliver them
};

std::map<long long, common::Pose2> readGroundTruth(const std::string& path) {
  std::map<long long, common::Pose2> gt;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    double t, x, y, z, qx, qy, qz, qw;
    ss >> t >> x >> y >> z >> qx >> qy >> qz >> qw;
    gt[std::llround(t * 1e4)] = common::Pose2(x, y, 2 * std::atan2(qz, qw));
  }
  return gt;
}

std::vector<Scan> scansWithGroundTruth(const std::string& name) {
  const auto gt = readGroundTruth(kShared + "/carmen/" + name + ".gt.tum");
  io::MeasurementStream s(kShared + "/carmen/" + name + ".log.gz", io::IngestParams{});
  std::vector<Scan> out;
  while (auto m = s.next()) {
    const auto it = gt.find(std::llround(m->stamp_s * 1e4));
    if (m->kind != io::SensorKind::Scan2D || it == gt.end()) continue;
    const auto& obs = dynamic_cast<const mrpt::obs::CObservation2DRangeScan&>(*m->obs);
    Scan sc{it->second, {}, {}};
    for (std::size_t i = 0; i < obs.getScanSize(); ++i) {
      sc.angles.push_back(obs.getScanAngle(i) + obs.sensorPose.yaw());
      sc.ranges.push_back(obs.getScanRange(i));
    }
    out.push_back(sc);
  }
  return out;
}

using Angles = std::function<double(const Scan&, std::size_t)>;

std::vector<Eigen::Vector2d> worldPoints(const Scan& s, const Angles& angle) {
  std::vector<Eigen::Vector2d> pts;
  for (std::size_t i = 0; i < s.ranges.size(); ++i) {
    if (s.ranges[i] <= 0.05 || s.ranges[i] > kMaxRange) continue;
    const double a = angle(s, i);
    pts.push_back(s.T_world_base * Eigen::Vector2d(s.ranges[i] * std::cos(a), s.ranges[i] * std::sin(a)));
  }
  return pts;
}

long long cellKey(const Eigen::Vector2d& p, int dx = 0, int dy = 0) {
  return (static_cast<long long>(std::floor(p.x() / kCell)) + dx) * 1000003LL + std::floor(p.y() / kCell) + dy;
}

double medianNeighbourDistance(const std::vector<Scan>& scans, const Angles& angle, std::size_t gap) {
  std::vector<double> d;
  for (std::size_t k = 0; k + gap < scans.size(); k += 3) {
    std::unordered_multimap<long long, Eigen::Vector2d> grid;
    for (const auto& p : worldPoints(scans[k], angle)) grid.emplace(cellKey(p), p);
    for (const auto& p : worldPoints(scans[k + gap], angle)) {
      double best = kCell;
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy) {
          const auto range = grid.equal_range(cellKey(p, dx, dy));
          for (auto it = range.first; it != range.second; ++it) best = std::min(best, (it->second - p).norm());
        }
      if (best < kCell) d.push_back(best);
    }
  }
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}
}  // namespace

TEST(CarmenConvention, OurRayDirectionsFitTheGroundTruthBest) {
  for (const char* name : {"intel", "aces"}) {
    const auto scans = scansWithGroundTruth(name);
    ASSERT_GT(scans.size(), 400u) << name;
    const Angles ours = [](const Scan& s, std::size_t i) { return s.angles[i]; };
    const Angles symmetric = [](const Scan& s, std::size_t i) { return s.angles[i] + 0.5 * kDeg; };
    const Angles naive = [](const Scan&, std::size_t i) { return (-90.0 + i * 180.0 / 179.0) * kDeg; };
    ASSERT_NEAR(ours(scans[0], 0), -90.0 * kDeg, 1e-6);
    const double d_ours = medianNeighbourDistance(scans, ours, 5);
    const double d_sym = medianNeighbourDistance(scans, symmetric, 5);
    const double d_naive = medianNeighbourDistance(scans, naive, 5);
    RecordProperty(std::string(name) + "_median_nn_m", std::to_string(d_ours));
    EXPECT_LT(d_ours, d_sym) << name;
    EXPECT_LT(d_ours, d_naive) << name;
    std::cout << name << ": median NN ours " << d_ours << " m, symmetric " << d_sym << " m, naive " << d_naive
              << " m\n";
  }
}
