// Loop verification matches many keyframes against the same few submaps; a
// submap (points + k-d tree + normals) is rebuilt only when the relative poses
// of its keyframes changed (an optimisation bent it) beyond a tolerance.
#pragma once

#include <map>
#include <memory>
#include <vector>

#include "slamnav/common/Pose2.h"
#include "slamnav/odometry/MatchTarget.h"

namespace slamnav::odometry {
class CorrelativeMatcher;
class LikelihoodGrid;
}  // namespace slamnav::odometry

namespace slamnav::slam {

/// A submap around one keyframe: points with k-d tree and normals, and (built
/// on the first wide search) its likelihood grid.
struct Submap {
  std::shared_ptr<const odometry::MatchTarget> target;
  std::shared_ptr<const odometry::LikelihoodGrid> grid;
  const odometry::LikelihoodGrid& gridFor(const odometry::CorrelativeMatcher& wide);
};

class SubmapCache {
 public:
  SubmapCache(std::size_t half_width, double voxel_m, double normal_radius_m, std::size_t capacity = 12);

  /// The submap around keyframe `center`, in its frame.
  std::shared_ptr<Submap> get(const std::vector<odometry::Points2>& keyframe_points_base,
                                                   const std::vector<common::Pose2>& T_map_kf, std::size_t center);
  std::size_t builds() const { return builds_; }

 private:
  struct Entry {
    std::vector<common::Pose2> T_center_kf;  ///< relative poses it was built with
    std::shared_ptr<Submap> submap;
    std::size_t last_use = 0;
  };
  std::vector<common::Pose2> relativePoses(const std::vector<common::Pose2>& T_map_kf, std::size_t center,
                                           std::size_t count) const;

  std::size_t half_width_;
  double voxel_m_, normal_radius_m_;
  std::size_t capacity_, clock_ = 0, builds_ = 0;
  std::map<std::size_t, Entry> entries_;
};

}  // namespace slamnav::slam
