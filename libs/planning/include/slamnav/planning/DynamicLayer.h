// Obstacle layer fed by live scans: marks echoes that the static map does not
// explain, clears every cell a ray passes through (max-range rays too), and
// forgets marks not re-observed within decay_time_s, so no ghost obstacles.
// Cost near a mark: min(base + gain * exp(-d / length), cap) (seed 001 §4.1).
// With the seed's length 2 m the extra cost is 37 % of the gain at 2 m and 8 %
// at 5 m (the seed's "13 % / 0.7 %" are exp(-d), i.e. a 1 m length).
#pragma once

#include <cstdint>
#include <vector>

#include "slamnav/config/Field.h"
#include "slamnav/planning/Costmap.h"
#include "slamnav/planning/LaserScan2.h"

namespace slamnav::planning {

struct DynamicLayerParams {
  double mark_max_range_m = 8.0;     ///< echoes farther than this only clear
  double clear_max_range_m = 10.0;   ///< rays (also no-echo rays) clear up to this
  double decay_time_s = 2.0;         ///< a mark not seen again for this long vanishes
  double static_match_radius_m = 0.1;  ///< echoes this close to a static obstacle are the map
  double cost_gain = 100.0;          ///< seed: 100
  double cost_length_m = 2.0;        ///< seed: d / 2.0
  /// The seed caps at 253, but 253 is the "inscribed" code (centre here = contact),
  /// which would make free cells near a pedestrian impassable; 252 keeps them
  /// the dearest passable cost. Set 253 to reproduce the seed exactly.
  double cost_cap = 252.0;
  double cost_cutoff = 1.0;          ///< contributions below this are not computed

  template <class V>
  void visit(V& v) {
    v.field("mark_max_range_m", mark_max_range_m, "echoes beyond this only clear", config::positive());
    v.field("clear_max_range_m", clear_max_range_m, "ray-tracing clearing range", config::positive());
    v.field("decay_time_s", decay_time_s, "time after which unseen marks vanish", config::positive());
    v.field("static_match_radius_m", static_match_radius_m, "echoes near static obstacles are not marked",
            config::nonNegative());
    v.field("cost_gain", cost_gain, "dynamic cost gain (seed 100)", config::between(0, 253));
    v.field("cost_length_m", cost_length_m, "dynamic cost decay length (seed 2.0)", config::positive());
    v.field("cost_cap", cost_cap, "cap of base+dynamic cost (seed 253)", config::between(1, 253));
    v.field("cost_cutoff", cost_cutoff, "smallest dynamic cost evaluated", config::positive());
  }
  void validate() const;
};

class DynamicLayer {
 public:
  /// The static costmap defines the geometry and which echoes are "the map".
  DynamicLayer(const Costmap& static_costmap, const DynamicLayerParams& p);

  /// Clear along every ray and every mark the beams see past, then mark the
  /// echoes (a scan cannot clear its own echoes).
  void addScan(const LaserScan2& scan);
  /// Drop marks older than decay_time_s at now_s.
  void decay(double now_s);
  /// base with the dynamic costs of the live marks (after decay(now_s)). base is
  /// the static costmap or any window of it (see CostmapWindow.h), e.g. the
  /// controller's local costmap; marks outside it still raise cost inside it.
  Costmap apply(const Costmap& base, double now_s);

  /// Live marks (exact right after decay() or apply()).
  std::size_t markCount() const;
  bool isMarked(int cx, int cy) const;

 private:
  void clearRay(const Eigen::Vector2i& from, const Eigen::Vector2i& to, bool include_end);
  void mark(std::size_t index, double stamp_s);
  void clearSeenThrough(const LaserScan2& scan);
  void addDynamicCost(std::uint8_t& cell, double d_m, double inscribed_m) const;

  DynamicLayerParams p_;
  GridGeometry geometry_;
  std::vector<std::uint8_t> near_static_;  ///< 1 where an echo is explained by the map
  std::vector<double> stamp_;              ///< last time marked; NaN when not marked
  std::vector<std::uint8_t> listed_;       ///< 1 when the index is in marked_
  std::vector<std::uint32_t> marked_;      ///< marked indices (may hold cleared ones until decay)
};

}  // namespace slamnav::planning
