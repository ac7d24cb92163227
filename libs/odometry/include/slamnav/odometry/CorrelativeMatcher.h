// Wide-basin matching of one scan against an arbitrary point set (a submap
// around a loop candidate): exhaustive correlative search over a window of
// (x, y, yaw) around the guess, made fast by branch-and-bound on a max-pyramid
// of the likelihood field (Olson, ICRA 2009; Hess et al., ICRA 2016), then a
// point-to-line ICP refinement. The loop-closure verifier's entry point.
#pragma once

#include <cstddef>

#include "slamnav/odometry/LikelihoodGrid.h"
#include "slamnav/odometry/MatchResult.h"
#include "slamnav/odometry/MatchTarget.h"
#include "slamnav/odometry/MatcherParams.h"

namespace slamnav::odometry {

/// Section chosen by the caller (e.g. [loop_search]); refinement uses a MatcherParams.
struct WideSearchParams {
  double linear_window_m = 2.0;      ///< +- around the guess, each axis
  double angular_window_deg = 30.0;  ///< +- around the guess
  double resolution_m = 0.05;        ///< likelihood grid cell
  double sigma_m = 0.1;              ///< likelihood field width
  int levels = 7;                    ///< pyramid depth (2^(levels-1) cells at the top)
  double min_score = 0.5;            ///< mean likelihood of the scan at the best pose, in [0, 1]
  double refine_correspondence_m = 0.3;

  template <class V>
  void visit(V& v) {
    v.field("linear_window_m", linear_window_m, "search +- this around the guess", config::nonNegative());
    v.field("angular_window_deg", angular_window_deg, "search +- this yaw", config::between(0, 180));
    v.field("resolution_m", resolution_m, "likelihood grid cell", config::positive());
    v.field("sigma_m", sigma_m, "likelihood field width", config::positive());
    v.field("levels", levels, "branch-and-bound pyramid depth", config::between(1, 12));
    v.field("min_score", min_score, "acceptance score", config::between(0, 1));
    v.field("refine_correspondence_m", refine_correspondence_m, "ICP refinement pairing", config::positive());
  }
  void validate() const {}
};

struct WideSearchResult {
  common::Pose2 T_target_source;  ///< best grid pose (before refinement)
  double score = 0.0;
  std::size_t nodes = 0;  ///< candidates scored (search effort)
  bool found = false;     ///< a pose scored at least min_score
};

struct WideMatchResult {
  MatchResult match;  ///< refined; status NoCandidate when the search found nothing
  WideSearchResult search;
};

class CorrelativeMatcher {
 public:
  CorrelativeMatcher(const WideSearchParams& params, const MatcherParams& refine);

  /// Branch-and-bound search only, on a prebuilt grid of the target.
  /// `linear_window_m` > 0 searches +- that instead of the configured window
  /// (the grid's margin stays the configured one's: shifted points beyond it score 0).
  WideSearchResult search(const Points2& source, const LikelihoodGrid& grid, const common::Pose2& guess,
                          double linear_window_m = 0.0) const;
  /// Grid of `target`, search, then ICP from the best pose.
  WideMatchResult match(const Points2& source, const MatchTarget& target, const common::Pose2& guess) const;
  LikelihoodGrid gridFor(const Points2& target_points) const;
  const WideSearchParams& params() const { return params_; }

 private:
  WideSearchParams params_;
  MatcherParams refine_;
};

}  // namespace slamnav::odometry
