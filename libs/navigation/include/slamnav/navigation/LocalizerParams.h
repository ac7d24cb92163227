// Settings of localization on a prior map ([localizer]): scan preprocessing,
// the tracking match, the confidence model, lost detection (hysteresis) and
// the global relocalization search.
#pragma once

#include "slamnav/config/Field.h"

namespace slamnav::navigation {

struct LocalizerParams {
  // Map and scan.
  int occupied_threshold = 65;       ///< occupancy percent of a map cell that becomes a map point
  double scan_min_range_m = 0.1;     ///< closer returns are dropped
  double scan_max_range_m = 30.0;    ///< farther returns are dropped
  double scan_voxel_m = 0.1;         ///< scan decimation before matching
  // Tracking (point-to-line ICP from the odometry prediction).
  double max_correspondence_m = 0.5;  ///< ICP pairing distance
  double inlier_distance_m = 0.15;    ///< a scan point this close to the map "overlaps"
  int max_iterations = 30;
  // Confidence = overlap * exp(-fitness^2 / 2 fitness_scale^2) * exp(-sigma_xy^2 / 2 position_std_scale^2)
  //              * degenerate_penalty^(degenerate dims).
  double fitness_scale_m = 0.1;
  double position_std_scale_m = 0.1;
  double degenerate_penalty = 0.7;
  // States with hysteresis: tracking -> degraded below degraded_below, back at
  // recover_above; lost after lost_after_scans bad scans in a row (fit quality
  // below lost_below, a failed match, or a correction beyond max_jump_*).
  double degraded_below = 0.5;
  double recover_above = 0.6;
  double lost_below = 0.7;  ///< on the fit quality (a good match in this simulator: ~0.97)
  int lost_after_scans = 5;
  double max_jump_m = 0.5;
  double max_jump_deg = 15.0;
  // Global relocalization: branch-and-bound correlative search per tile over the
  // map's free space, the best hypotheses verified by ICP.
  double reloc_tile_m = 6.0;          ///< tile edge
  int reloc_heading_sectors = 4;      ///< each tile searched per heading sector (best pose of each)
  int reloc_per_tile = 3;             ///< distinct best poses a tile keeps for verification
  double reloc_resolution_m = 0.1;    ///< likelihood grid cell of the search
  double reloc_sigma_m = 0.15;        ///< likelihood field width
  int reloc_levels = 6;               ///< pyramid depth
  double reloc_heading_step_cells = 2;  ///< heading step: a far scan point moves this many cells
  double reloc_min_score = 0.35;      ///< mean likelihood a tile's best pose needs
  int reloc_hypotheses = 8;           ///< best tile poses verified by ICP
  double reloc_min_confidence = 0.6;  ///< verified confidence needed to accept
  double reloc_ambiguity_m = 1.0;     ///< a rival farther than this ...
  double reloc_min_margin = 0.1;      ///< ... within this confidence of the best = ambiguous
  double reloc_period_s = 1.0;        ///< while lost, one attempt per this period

  template <class V>
  void visit(V& v) {
    v.field("occupied_threshold", occupied_threshold, "occupancy percent of a map cell used as a map point",
            config::between(1, 100));
    v.field("scan_min_range_m", scan_min_range_m, "scan returns closer than this are dropped", config::nonNegative());
    v.field("scan_max_range_m", scan_max_range_m, "scan returns farther than this are dropped", config::positive());
    v.field("scan_voxel_m", scan_voxel_m, "scan decimation voxel", config::positive());
    v.field("max_correspondence_m", max_correspondence_m, "tracking ICP pairing distance", config::positive());
    v.field("inlier_distance_m", inlier_distance_m, "scan point this close to the map overlaps", config::positive());
    v.field("max_iterations", max_iterations, "tracking ICP iterations", config::between(1, 1000));
    v.field("fitness_scale_m", fitness_scale_m, "confidence: inlier RMS scale", config::positive());
    v.field("position_std_scale_m", position_std_scale_m, "confidence: position std scale", config::positive());
    v.field("degenerate_penalty", degenerate_penalty, "confidence factor per unconstrained direction",
            config::between(0, 1));
    v.field("degraded_below", degraded_below, "tracking -> degraded below this confidence", config::between(0, 1));
    v.field("recover_above", recover_above, "degraded -> tracking at this confidence", config::between(0, 1));
    v.field("lost_below", lost_below, "a scan whose fit quality (overlap, fitness) is below this is bad", config::between(0, 1));
    v.field("lost_after_scans", lost_after_scans, "bad scans in a row that mean lost", config::between(1, 10000));
    v.field("max_jump_m", max_jump_m, "larger correction of the odometry prediction is bad", config::positive());
    v.field("max_jump_deg", max_jump_deg, "larger heading correction is bad", config::positive());
    v.field("reloc_tile_m", reloc_tile_m, "relocalization tile edge", config::positive());
    v.field("reloc_heading_sectors", reloc_heading_sectors, "heading sectors searched separately in each tile",
            config::between(1, 36));
    v.field("reloc_per_tile", reloc_per_tile, "distinct best poses a tile keeps for ICP verification",
            config::between(1, 36));
    v.field("reloc_resolution_m", reloc_resolution_m, "relocalization grid cell", config::positive());
    v.field("reloc_sigma_m", reloc_sigma_m, "relocalization likelihood width", config::positive());
    v.field("reloc_levels", reloc_levels, "relocalization pyramid depth", config::between(1, 12));
    v.field("reloc_heading_step_cells", reloc_heading_step_cells,
            "relocalization heading step, in cells moved by a far scan point", config::between(0.5, 10));
    v.field("reloc_min_score", reloc_min_score, "mean likelihood of a tile's best pose", config::between(0, 1));
    v.field("reloc_hypotheses", reloc_hypotheses, "hypotheses verified by ICP", config::between(1, 1000));
    v.field("reloc_min_confidence", reloc_min_confidence, "fit quality to accept a relocalization",
            config::between(0, 1));
    v.field("reloc_ambiguity_m", reloc_ambiguity_m, "rivals farther than this can make it ambiguous",
            config::positive());
    v.field("reloc_min_margin", reloc_min_margin, "fit quality lead over a distant rival", config::between(0, 1));
    v.field("reloc_period_s", reloc_period_s, "one relocalization attempt per this period while lost",
            config::nonNegative());
  }
  void validate() const {
    if (scan_max_range_m <= scan_min_range_m) throw config::InvalidParam("scan_max_range_m", "must exceed scan_min_range_m");
    if (recover_above < degraded_below) throw config::InvalidParam("recover_above", "must be >= degraded_below");
  }
};

}  // namespace slamnav::navigation
