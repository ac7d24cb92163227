#include "slamnav/odometry3d/LoamFeatures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace slamnav::odometry3d {

namespace {
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

/// LOAM eq. (1) for each point of one ring with hw neighbours on both sides.
void ringCurvature(const Cloud3& c, const std::vector<int>& ring, int hw, std::vector<float>& curv) {
  const int n = int(ring.size());
  for (int k = hw; k + hw < n; ++k) {
    const Eigen::Vector3f pi = c.xyz.col(ring[k]);
    Eigen::Vector3f s = Eigen::Vector3f::Zero();
    for (int j = -hw; j <= hw; ++j)
      if (j != 0) s += c.xyz.col(ring[k + j]) - pi;
    const float r = pi.norm();
    if (r > 0) curv[ring[k]] = s.norm() / (2.0f * float(hw) * r);
  }
}

/// Pick up to `quota` points of ring[b, e) by curvature, best first, that pass
/// `accept`, suppressing the hw neighbours of each pick (LOAM's spread rule).
template <class Accept>
void pickInSector(const std::vector<int>& ring, int b, int e, int hw, int quota, bool highest,
                  const std::vector<float>& curv, std::vector<char>& taken, Accept accept, std::vector<int>& out) {
  std::vector<int> order;
  for (int k = b; k < e; ++k)
    if (!std::isnan(curv[ring[k]])) order.push_back(k);
  std::sort(order.begin(), order.end(), [&](int a, int bb) {
    return highest ? curv[ring[a]] > curv[ring[bb]] : curv[ring[a]] < curv[ring[bb]];
  });
  int picked = 0;
  for (int k : order) {
    if (picked >= quota) break;
    if (taken[k] || !accept(curv[ring[k]])) continue;
    out.push_back(ring[k]);
    ++picked;
    for (int j = std::max(0, k - hw); j <= std::min(int(ring.size()) - 1, k + hw); ++j) taken[j] = 1;
  }
}
}  // namespace

std::vector<int> capByCurvature(std::vector<int> idx, const std::vector<float>& curv, std::size_t cap, bool highest) {
  auto better = [&](int a, int b) { return highest ? curv[a] > curv[b] : curv[a] < curv[b]; };
  if (idx.size() > cap) {
    std::nth_element(idx.begin(), idx.begin() + long(cap), idx.end(), better);
    idx.resize(cap);
  }
  std::sort(idx.begin(), idx.end(), better);
  return idx;
}

Features extractFeatures(const Cloud3& c, const FeatureParams& p) {
  if (c.ring.size() != c.size()) throw std::invalid_argument("extractFeatures: the cloud has no ring numbers");
  Features f;
  f.curvature.assign(c.size(), kNaN);
  std::map<int, std::vector<int>> rings;
  for (std::size_t i = 0; i < c.size(); ++i) rings[c.ring[i]].push_back(int(i));
  const int hw = p.half_window;
  for (auto& [id, ring] : rings) {
    (void)id;
    ringCurvature(c, ring, hw, f.curvature);
    std::vector<char> taken_edge(ring.size(), 0), taken_plane(ring.size(), 0);
    const int n = int(ring.size());
    for (int s = 0; s < p.sectors; ++s) {
      const int b = n * s / p.sectors, e = n * (s + 1) / p.sectors;
      pickInSector(ring, b, e, hw, p.edges_per_sector, true, f.curvature, taken_edge,
                   [&](float cv) { return cv > p.edge_threshold; }, f.edges);
      pickInSector(ring, b, e, hw, p.planar_per_sector, false, f.curvature, taken_plane,
                   [&](float cv) { return cv < p.planar_threshold; }, f.planar);
    }
  }
  // The seed's per-sweep cap: keep the sharpest edges and the flattest planes.
  f.edges = capByCurvature(std::move(f.edges), f.curvature, std::size_t(p.max_edges_per_sweep), true);
  f.planar = capByCurvature(std::move(f.planar), f.curvature, std::size_t(p.max_planar_per_sweep), false);
  return f;
}

}  // namespace slamnav::odometry3d
