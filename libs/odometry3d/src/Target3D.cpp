#include "slamnav/odometry3d/Target3D.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace slamnav::odometry3d {

Target3D::Target3D(const Target3DParams& p) : params_(p) {}

Target3D::Target3D(const Eigen::Matrix3Xf& points, const Target3DParams& p) : params_(p) {
  index_.reserve(std::size_t(points.cols()) / 4 + 16);
  slots_.reserve(std::size_t(points.cols()) / 4 + 16);
  pool_.reserve(std::size_t(points.cols()) / 4 + 16);
  insert(points);
}

Target3D::Voxel& Target3D::voxelAt(const VoxelKey& k) {
  if (const std::uint32_t s = slots_.find(k); s != VoxelSlotTable::kNone) return pool_[s];
  std::uint32_t s = std::uint32_t(pool_.size());
  if (free_.empty()) {
    pool_.emplace_back();
  } else {
    s = free_.back();
    free_.pop_back();
  }
  index_.emplace(k, s);
  slots_.insert(k, s);
  return pool_[s];
}

const Target3D::Voxel* Target3D::find(const VoxelKey& k) const {
  const std::uint32_t s = slots_.find(k);
  return s == VoxelSlotTable::kNone ? nullptr : &pool_[s];
}

void Target3D::erase(const VoxelKey& k, std::uint32_t slot) {
  n_points_ -= pool_[slot].points.size();
  pool_[slot] = Voxel{};  // releases its buffers
  free_.push_back(slot);
  slots_.erase(k);
}

VoxelKey Target3D::keyOf(const Eigen::Vector3d& p) const {
  const double inv = 1.0 / params_.voxel_m;
  return {std::int32_t(std::floor(p.x() * inv)), std::int32_t(std::floor(p.y() * inv)),
          std::int32_t(std::floor(p.z() * inv))};
}

void Target3D::insert(const Eigen::Matrix3Xf& points) {
  std::unordered_set<VoxelKey, VoxelKeyHash> touched;
  const float min_d2 = float(params_.min_point_distance_m * params_.min_point_distance_m);
  const std::size_t max_pts = std::size_t(params_.max_points_per_voxel);
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Eigen::Vector3f p = points.col(i);
    if (!p.allFinite()) continue;
    const Eigen::Vector3d pd = p.cast<double>();
    const VoxelKey k = keyOf(pd);
    Voxel& v = voxelAt(k);
    touched.insert(k);
    v.n += 1;
    v.sum += pd;
    v.sum_outer += pd * pd.transpose();
    if (v.points.size() >= max_pts) continue;
    bool close = false;
    for (const auto& q : v.points)
      if ((q - p).squaredNorm() < min_d2) { close = true; break; }
    if (close) continue;
    v.points.push_back(p);
    v.normals.emplace_back(Eigen::Vector3f::Zero());
    v.has_normal.push_back(0);
    ++n_points_;
  }
  // After the whole batch, so that the new points see each other.
  for (const VoxelKey& k : touched) updateCell(pool_[slots_.find(k)]);
  if (params_.normal_neighbours == 0) return;  // voxel planes: done in updateCell
  for (const VoxelKey& k : touched) {
    Voxel& v = pool_[slots_.find(k)];
    for (std::size_t j = v.normals_done; j < v.points.size(); ++j) computeNormal(v.points[j], v.normals[j], v.has_normal[j]);
    v.normals_done = std::uint32_t(v.points.size());
  }
}

void Target3D::updateCell(Voxel& v) const {
  v.cell.valid = false;
  v.has_plane = false;
  const bool planes = params_.normal_neighbours == 0;
  const double needed = planes ? std::min<double>(params_.ndt_min_points_per_cell, params_.normal_min_neighbours)
                               : params_.ndt_min_points_per_cell;
  if (v.n < std::max(3.0, needed)) return;
  const Eigen::Vector3d mean = v.sum / v.n;
  const Eigen::Matrix3d cov = (v.sum_outer - v.n * mean * mean.transpose()) / (v.n - 1);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  Eigen::Vector3d lambda = es.eigenvalues();
  // A plane: thin across (smallest / middle <= planarity) and not a line (middle / largest >=
  // planarity): the points of one ring or grid line in a voxel have no defined normal (any
  // direction across the line would pass the first test and fake a constraint).
  if (planes && v.n >= params_.normal_min_neighbours && lambda(1) > 0 &&
      lambda(0) <= params_.normal_max_planarity * lambda(1) && lambda(1) >= params_.normal_max_planarity * lambda(2)) {
    v.plane_normal = es.eigenvectors().col(0).cast<float>();
    v.has_plane = true;
  }
  if (v.n < params_.ndt_min_points_per_cell) return;
  // Magnusson's regularisation: no eigenvalue below 1% of the largest (thesis
  // §6.2), and none below (1 cm)^2 so a perfect plane stays invertible.
  const double floor_ = std::max(0.01 * lambda(2), 1e-4);
  for (int i = 0; i < 3; ++i) lambda(i) = std::max(lambda(i), floor_);
  v.cell.mean = mean;
  v.cell.inv_cov = es.eigenvectors() * lambda.cwiseInverse().asDiagonal() * es.eigenvectors().transpose();
  v.cell.valid = true;
}

void Target3D::computeNormal(const Eigen::Vector3f& p, Eigen::Vector3f& normal, std::uint8_t& ok) const {
  // k nearest within a voxel edge, then the smallest principal axis.
  const float r = float(params_.voxel_m);
  const std::size_t k = std::size_t(params_.normal_neighbours);
  std::vector<std::pair<float, Eigen::Vector3f>> nb;
  nb.reserve(64);
  const double inv = 1.0 / params_.voxel_m;
  const VoxelKey lo{int(std::floor((p.x() - r) * inv)), int(std::floor((p.y() - r) * inv)), int(std::floor((p.z() - r) * inv))};
  const VoxelKey hi{int(std::floor((p.x() + r) * inv)), int(std::floor((p.y() + r) * inv)), int(std::floor((p.z() + r) * inv))};
  for (int x = lo.x; x <= hi.x; ++x)
    for (int y = lo.y; y <= hi.y; ++y)
      for (int z = lo.z; z <= hi.z; ++z) {
        const Voxel* v = find({x, y, z});
        if (!v) continue;
        for (const auto& q : v->points) {
          const float d2 = (q - p).squaredNorm();
          if (d2 <= r * r) nb.emplace_back(d2, q);
        }
      }
  ok = 0;
  if (nb.size() < std::size_t(params_.normal_min_neighbours)) return;
  if (nb.size() > k) {
    std::nth_element(nb.begin(), nb.begin() + long(k), nb.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    nb.resize(k);
  }
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& e : nb) mean += e.second.cast<double>();
  mean /= double(nb.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto& e : nb) {
    const Eigen::Vector3d d = e.second.cast<double>() - mean;
    C += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  const Eigen::Vector3d l = es.eigenvalues();
  if (l(1) <= 0 || l(0) > params_.normal_max_planarity * l(1)) return;
  normal = es.eigenvectors().col(0).cast<float>();
  ok = 1;
}

std::optional<Target3D::Neighbour> Target3D::nearest(const Eigen::Vector3f& p, float max_dist_m) const {
  const double inv = 1.0 / params_.voxel_m;
  const float edge = float(params_.voxel_m);
  // Search at most the 27 voxels around p (KISS-ICP): beyond one voxel edge a
  // nearest neighbour is not worth the cost (a 2 m ball over 1 m voxels is 125).
  // Exact pruning: p's own voxel first, then only the neighbours whose box is
  // nearer than the best point so far (usually 0-3 of 26).
  const float r = std::min(max_dist_m, edge);
  const int x0 = int(std::floor((p.x() - r) * inv)), x1 = int(std::floor((p.x() + r) * inv));
  const int y0 = int(std::floor((p.y() - r) * inv)), y1 = int(std::floor((p.y() + r) * inv));
  const int z0 = int(std::floor((p.z() - r) * inv)), z1 = int(std::floor((p.z() + r) * inv));
  const int cx = int(std::floor(p.x() * inv)), cy = int(std::floor(p.y() * inv)), cz = int(std::floor(p.z() * inv));
  float best = r * r;
  const Voxel* bv = nullptr;
  std::size_t bi = 0;
  auto scan = [&](const Voxel& v) {
    const auto& pts = v.points;
    for (std::size_t j = 0; j < pts.size(); ++j) {
      const float d2 = (pts[j] - p).squaredNorm();
      if (d2 < best) {
        best = d2;
        bv = &v;
        bi = j;
      }
    }
  };
  if (const Voxel* v = find({cx, cy, cz})) scan(*v);
  // Squared distance from p to the slab [i, i + 1) * edge along one axis.
  auto gap2 = [edge](float q, int i) {
    const float lo = float(i) * edge, hi = lo + edge;
    const float d = q < lo ? lo - q : (q > hi ? q - hi : 0.f);
    return d * d;
  };
  for (int x = x0; x <= x1; ++x) {
    const float gx = gap2(p.x(), x);
    if (gx >= best) continue;
    for (int y = y0; y <= y1; ++y) {
      const float gxy = gx + gap2(p.y(), y);
      if (gxy >= best) continue;
      for (int z = z0; z <= z1; ++z) {
        if (x == cx && y == cy && z == cz) continue;
        if (gxy + gap2(p.z(), z) >= best) continue;
        if (const Voxel* v = find({x, y, z})) scan(*v);
      }
    }
  }
  if (!bv) return std::nullopt;
  if (params_.normal_neighbours == 0) return Neighbour{bv->points[bi], bv->plane_normal, bv->has_plane, best};
  return Neighbour{bv->points[bi], bv->normals[bi], bv->has_normal[bi] != 0, best};
}

void Target3D::cellsAround(const Eigen::Vector3d& p, std::vector<const NdtCell*>& out) const {
  out.clear();
  static const int kOffsets[7][3] = {{0, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const VoxelKey k = keyOf(p);
  for (const auto& o : kOffsets) {
    const Voxel* v = find({k.x + o[0], k.y + o[1], k.z + o[2]});
    if (v && v->cell.valid) out.push_back(&v->cell);
  }
}

void Target3D::removeFarFrom(const Eigen::Vector3d& c, double radius_m) {
  const double r2 = radius_m * radius_m;
  for (auto it = index_.begin(); it != index_.end();) {
    const Eigen::Vector3d centre = (Eigen::Vector3d(it->first.x, it->first.y, it->first.z) + Eigen::Vector3d::Constant(0.5)) * params_.voxel_m;
    if ((centre - c).squaredNorm() > r2) {
      erase(it->first, it->second);
      it = index_.erase(it);
    } else {
      ++it;
    }
  }
}

void Target3D::shrinkTo(std::size_t max_points, const Eigen::Vector3d& c, int thin_to_points) {
  if (n_points_ <= max_points) return;
  std::vector<std::pair<double, VoxelKey>> byDist;
  byDist.reserve(index_.size());
  for (const auto& [k, slot] : index_) {
    (void)slot;
    byDist.emplace_back((Eigen::Vector3d(k.x + 0.5, k.y + 0.5, k.z + 0.5) * params_.voxel_m - c).squaredNorm(), k);
  }
  std::sort(byDist.begin(), byDist.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  // 1. Thin the farthest voxels (statistics, Gaussian and plane kept).
  if (thin_to_points > 0) {
    const std::size_t keep = std::size_t(thin_to_points);
    for (const auto& e : byDist) {
      if (n_points_ <= max_points) return;
      Voxel& v = pool_[slots_.find(e.second)];
      if (v.points.size() <= keep) continue;
      n_points_ -= v.points.size() - keep;
      v.points.resize(keep);
      v.normals.resize(keep);
      v.has_normal.resize(keep);
      v.normals_done = std::min<std::uint32_t>(v.normals_done, std::uint32_t(keep));
    }
  }
  // 2. Drop the farthest voxels.
  for (const auto& e : byDist) {
    if (n_points_ <= max_points) break;
    const auto it = index_.find(e.second);
    erase(it->first, it->second);
    index_.erase(it);
  }
}

Eigen::Matrix3Xf Target3D::points() const {
  Eigen::Matrix3Xf out(3, Eigen::Index(n_points_));
  Eigen::Index i = 0;
  for (const auto& [k, slot] : index_) {
    (void)k;
    for (const auto& p : pool_[slot].points) out.col(i++) = p;
  }
  return out;
}

}  // namespace slamnav::odometry3d
