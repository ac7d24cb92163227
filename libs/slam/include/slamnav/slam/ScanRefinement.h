// Final per-scan refinement: once the graph is solved, every scan is matched
// against the (now consistent) submap of the keyframes around it, starting from
// its interpolated pose, so neighbouring scans agree with the same map rather
// than each inheriting front-end drift between keyframes. Gated: a scan keeps
// its interpolated pose when the match is poor, degenerate or moves it too far
// (with [refinement] degeneracy_min_support: along its degenerate directions only).
// Keyframe scans keep their solved graph pose: their submap contains their own
// points, so the match would only pull them back towards themselves.
#pragma once

#include <cstdint>
#include <vector>

#include "slamnav/common/Pose2.h"
#include "slamnav/config/Field.h"
#include "slamnav/odometry/ScanMatcher.h"
#include "slamnav/slam/SubmapCache.h"

namespace slamnav::slam {

/// Section [refinement].
struct RefinementParams {
  bool enabled = true;
  double max_correction_m = 0.3;
  double max_correction_deg = 3.0;
  double min_overlap = 0.6;
  double max_fitness_m = 0.08;
  double max_correspondence_m = 0.3;
  /// Scans are matched against the submap of the nearest keyframe whose index is a
  /// multiple of this: a submap spans many keyframes, so neighbours can share one
  /// instead of each keyframe building its own (1 = the scan's own keyframe).
  std::uint32_t submap_stride = 3;
  /// Localizability (odometry/Localizability2D.h) of each refinement match: > 0 = a
  /// direction with fewer supporting pairs is degenerate and the scan keeps its
  /// interpolated pose along it (refined in the others: no jitter along a corridor);
  /// 0 = the loop matcher's own test, and a degenerate match keeps the interpolated pose.
  double degeneracy_min_support = 0;

  template <class V>
  void visit(V& v) {
    v.field("enabled", enabled, "refine every scan against the final submaps");
    v.field("max_correction_m", max_correction_m, "keep the interpolated pose beyond this change", config::positive());
    v.field("max_correction_deg", max_correction_deg, "... or this turn", config::positive());
    v.field("min_overlap", min_overlap, "accept: inlier fraction at least", config::between(0, 1));
    v.field("max_fitness_m", max_fitness_m, "accept: inlier RMS at most", config::positive());
    v.field("max_correspondence_m", max_correspondence_m, "pairing distance", config::positive());
    v.field("submap_stride", submap_stride,
            "match against the submap of the nearest keyframe whose index is a multiple of this (fewer submaps)",
            config::between(1, 1000));
    v.field("degeneracy_min_support", degeneracy_min_support,
            "> 0: fewer supporting pairs along a direction = keep the interpolated pose along it, refine the rest",
            config::nonNegative());
  }
  void validate() const {}
};

struct RefinementStats {
  std::size_t refined = 0, kept = 0, keyframes = 0;
  std::size_t skipped = 0;  ///< is_keyframe[i] == 2 (stationary scans, placed by the caller)
};

/// `T_map_scan[i]` (interpolated) refined in place; `scan_keyframe[i]` is the keyframe
/// whose submap scan i is matched against; scans with `is_keyframe[i]` are left as they are
/// (1: keyframes, 2: scans the caller places itself, e.g. stationary ones).
RefinementStats refineScanPoses(std::vector<common::Pose2>& T_map_scan, const std::vector<odometry::Points2>& scan_points,
                                const std::vector<std::size_t>& scan_keyframe, const std::vector<char>& is_keyframe,
                                const std::vector<odometry::Points2>& keyframe_points,
                                const std::vector<common::Pose2>& T_map_kf, SubmapCache& submaps,
                                const odometry::ScanMatcher& matcher, const RefinementParams& params);

}  // namespace slamnav::slam
