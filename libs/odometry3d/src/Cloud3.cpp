#include "slamnav/odometry3d/Cloud3.h"

namespace slamnav::odometry3d {

Cloud3 selectPoints(const Cloud3& c, const std::vector<int>& idx) {
  Cloud3 out;
  out.stamp_s = c.stamp_s;
  out.xyz.resize(3, static_cast<Eigen::Index>(idx.size()));
  const bool t = c.time_s.size() == c.size(), r = c.ring.size() == c.size(), i = c.intensity.size() == c.size();
  if (t) out.time_s.reserve(idx.size());
  if (r) out.ring.reserve(idx.size());
  if (i) out.intensity.reserve(idx.size());
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const int j = idx[k];
    out.xyz.col(static_cast<Eigen::Index>(k)) = c.xyz.col(j);
    if (t) out.time_s.push_back(c.time_s[j]);
    if (r) out.ring.push_back(c.ring[j]);
    if (i) out.intensity.push_back(c.intensity[j]);
  }
  return out;
}

Cloud3 transformCloud(const Cloud3& c, const Eigen::Isometry3d& T) {
  Cloud3 out = c;
  const Eigen::Matrix3f R = T.rotation().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  out.xyz = (R * c.xyz).colwise() + t;
  return out;
}

namespace {
template <class A>
A joined(const A& a, std::size_t na, const A& b, std::size_t nb) {
  if (a.size() != na || b.size() != nb) return {};
  A out = a;
  out.insert(out.end(), b.begin(), b.end());
  return out;
}
}  // namespace

Cloud3 concatenate(const Cloud3& a, const Cloud3& b) {
  Cloud3 out;
  out.stamp_s = a.stamp_s;
  out.xyz.resize(3, a.xyz.cols() + b.xyz.cols());
  out.xyz << a.xyz, b.xyz;
  out.time_s = joined(a.time_s, a.size(), b.time_s, b.size());
  out.ring = joined(a.ring, a.size(), b.ring, b.size());
  out.intensity = joined(a.intensity, a.size(), b.intensity, b.size());
  return out;
}

}  // namespace slamnav::odometry3d
