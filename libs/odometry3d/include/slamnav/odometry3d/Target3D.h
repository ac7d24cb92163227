// What a 3D source is registered against: a voxel hash of points (KISS-ICP
// style, at most max_points_per_voxel per voxel) with, per point, a plane
// normal from its neighbours (point-to-plane ICP) — or, with normal_neighbours
// = 0, the plane of its voxel's Gaussian — and, per voxel, the Gaussian of every
// point offered to it (NDT cells). Inserting updates only the touched voxels. Frame-to-frame: build one from the
// previous sweep; scan-to-map: LocalMap3D keeps one up to date.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "slamnav/config/Field.h"
#include "slamnav/odometry3d/VoxelSlotTable.h"

namespace slamnav::odometry3d {

struct Target3DParams {
  double voxel_m = 1.0;            ///< voxel edge = NDT cell edge
  int max_points_per_voxel = 20;   ///< later points of a full voxel only update its Gaussian
  double min_point_distance_m = 0.1;  ///< a point this close to a kept one of its voxel is not kept
  /// k of the k-nearest neighbourhood of a point's normal; 0: every point of a voxel takes the
  /// plane of the voxel's Gaussian (all points ever offered, so one sweep's ring pattern cannot
  /// fake a line; no neighbour search at insert). See docs/benchmarks.md, section odometry3d.
  /// Default 0 (voxel planes): with 0.2 deg VLP-16 rings 10-NN normals fit ring lines (campus: stuck, 100 %).
  int normal_neighbours = 0;
  int normal_min_neighbours = 5;   ///< fewer within a voxel edge: no normal
  /// Smallest / middle eigenvalue above this: not a plane, no normal (0.05 for voxel planes; 0.15 was k-NN's).
  /// Voxel planes also need middle / largest >= this (a line has no normal).
  double normal_max_planarity = 0.05;
  int ndt_min_points_per_cell = 5;     ///< fewer: the cell has no Gaussian

  template <class V>
  void visit(V& v) {
    v.field("voxel_m", voxel_m, "voxel edge (also the NDT cell)", config::positive());
    v.field("max_points_per_voxel", max_points_per_voxel, "points kept per voxel", config::between(1, 10000));
    v.field("min_point_distance_m", min_point_distance_m, "spacing of kept points", config::nonNegative());
    v.field("normal_neighbours", normal_neighbours, "neighbours of a normal (0 = the voxel's plane)",
            config::between(0, 100));
    v.field("normal_min_neighbours", normal_min_neighbours, "fewer = no normal", config::between(3, 100));
    v.field("normal_max_planarity", normal_max_planarity, "plane test (eigenvalue ratio)", config::between(0, 1));
    v.field("ndt_min_points_per_cell", ndt_min_points_per_cell, "points of an NDT Gaussian", config::between(3, 100000));
  }
  void validate() const {
    if (normal_neighbours > 0 && normal_neighbours < 3)
      throw config::InvalidParam("normal_neighbours", "must be 0 (voxel planes) or >= 3");
    if (normal_neighbours > 0 && normal_min_neighbours > normal_neighbours)
      throw config::InvalidParam("normal_min_neighbours", "must be <= normal_neighbours");
  }
};

struct VoxelKeyHash {
  std::size_t operator()(const VoxelKey& k) const {
    return (std::size_t(std::uint32_t(k.x)) * 73856093u) ^ (std::size_t(std::uint32_t(k.y)) * 19349669u) ^
           (std::size_t(std::uint32_t(k.z)) * 83492791u);
  }
};

/// An NDT cell: mean and regularised inverse covariance.
struct NdtCell {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inv_cov = Eigen::Matrix3d::Zero();
  bool valid = false;
};

class Target3D {
 public:
  explicit Target3D(const Target3DParams& p = {});
  /// Every column of `points` inserted (one frame-to-frame target).
  Target3D(const Eigen::Matrix3Xf& points, const Target3DParams& p);

  /// Insert points (target frame); normals of the newly kept points and the
  /// Gaussians of the touched voxels are computed after the whole batch.
  void insert(const Eigen::Matrix3Xf& points);
  /// Drop every voxel whose centre is farther than radius_m from `centre`.
  void removeFarFrom(const Eigen::Vector3d& centre, double radius_m);
  /// Bring the map to at most max_points: with thin_to_points > 0 the farthest voxels from `centre`
  /// first keep only their first thin_to_points points (their Gaussian and plane stay: a far wall
  /// keeps constraining the pose), then, if still over, the farthest voxels are dropped.
  void shrinkTo(std::size_t max_points, const Eigen::Vector3d& centre, int thin_to_points = 0);

  struct Neighbour {
    Eigen::Vector3f point;
    Eigen::Vector3f normal;  ///< unit; meaningful when has_normal
    bool has_normal = false;
    float distance2 = 0;
  };
  /// Nearest kept point within min(max_dist_m, voxel_m) (searched in the voxels that ball overlaps).
  std::optional<Neighbour> nearest(const Eigen::Vector3f& p, float max_dist_m) const;
  /// The NDT cell of the voxel containing p and of its 6 face neighbours that have a Gaussian (DIRECT7).
  void cellsAround(const Eigen::Vector3d& p, std::vector<const NdtCell*>& out) const;

  std::size_t size() const { return n_points_; }
  std::size_t voxelCount() const { return index_.size(); }
  bool empty() const { return n_points_ == 0; }
  const Target3DParams& params() const { return params_; }
  /// All kept points (for writers and tests), voxel by voxel.
  Eigen::Matrix3Xf points() const;

 private:
  struct Voxel {
    std::vector<Eigen::Vector3f> points;
    std::vector<Eigen::Vector3f> normals;
    std::vector<std::uint8_t> has_normal;
    std::uint32_t normals_done = 0;  ///< points[0 .. normals_done) have their normal computed
    Eigen::Vector3f plane_normal = Eigen::Vector3f::Zero();  ///< normal_neighbours = 0: the voxel's plane
    bool has_plane = false;
    double n = 0;                   ///< Gaussian statistics of every point offered
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d sum_outer = Eigen::Matrix3d::Zero();
    NdtCell cell;
  };
  VoxelKey keyOf(const Eigen::Vector3d& p) const;
  void updateCell(Voxel& v) const;
  void computeNormal(const Eigen::Vector3f& p, Eigen::Vector3f& normal, std::uint8_t& ok) const;

  Target3DParams params_;
  /// Voxel of key k, created empty when absent (a reference valid until the next creation).
  Voxel& voxelAt(const VoxelKey& k);
  const Voxel* find(const VoxelKey& k) const;
  void erase(const VoxelKey& k, std::uint32_t slot);

  // index_ gives the iteration order (eviction ties, points()); lookups (nearest() makes 1-27 per
  // query) go through the flat slots_ table, one cache line instead of a node-chain walk.
  std::unordered_map<VoxelKey, std::uint32_t, VoxelKeyHash> index_;
  VoxelSlotTable slots_;
  std::vector<Voxel> pool_;
  std::vector<std::uint32_t> free_;  ///< pool_ slots of erased voxels
  std::size_t n_points_ = 0;
};

}  // namespace slamnav::odometry3d
