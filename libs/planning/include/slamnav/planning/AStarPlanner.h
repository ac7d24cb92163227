// Cost-aware A* on a costmap: 8-connected, no corner cutting, octile
// heuristic, typed failures returned in the result. The planner keeps its
// search buffers between calls (a 2000x2000 map is not re-allocated per plan).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "slamnav/config/Field.h"
#include "slamnav/planning/Costmap.h"

namespace slamnav::planning {

struct AStarParams {
  /// 0 = shortest path; higher keeps to corridor centres. On the benchmark maze
  /// 1.0 gives paths 3-4 % longer than the shortest, 3.0 gives 7-9 % and ~0.2 m more clearance.
  double cost_weight = 1.0;
  bool allow_unknown = false;        ///< plan through unknown cells
  double timeout_ms = 5000.0;        ///< wall-clock budget of one search (0 = none)
  std::uint64_t max_expansions = 0;  ///< deterministic budget (0 = none)
  double start_escape_radius_m = 0.5;  ///< how far from the start inscribed cells may be crossed

  template <class V>
  void visit(V& v) {
    v.field("cost_weight", cost_weight, "weight of the costmap cost in the step cost", config::nonNegative());
    v.field("allow_unknown", allow_unknown, "plan through unknown cells");
    v.field("timeout_ms", timeout_ms, "search time budget, 0 = none", config::nonNegative());
    v.field("max_expansions", max_expansions, "search expansion budget, 0 = none");
    v.field("start_escape_radius_m", start_escape_radius_m,
            "radius around a start inside the inscribed zone that may be crossed", config::nonNegative());
  }
  void validate() const {}
};

enum class PlanStatus { Success, StartOutsideMap, GoalOutsideMap, StartOccupied, GoalOccupied, NoPath, TimedOut };
std::string toString(PlanStatus s);

struct PlanResult {
  PlanStatus status = PlanStatus::NoPath;
  std::vector<Eigen::Vector2i> cells;    ///< start to goal, 8-connected
  std::vector<Eigen::Vector2d> points;   ///< map-frame cell centres of `cells`
  double cost = 0;                       ///< sum of edge costs, in cells
  double length_m = 0;                   ///< polyline length of `points`
  std::uint64_t expansions = 0;
  bool ok() const { return status == PlanStatus::Success; }
};

class AStarPlanner {
 public:
  explicit AStarPlanner(const AStarParams& p = {});
  ~AStarPlanner();
  AStarPlanner(AStarPlanner&&) noexcept;
  AStarPlanner& operator=(AStarPlanner&&) noexcept;

  /// Plan from the map-frame start to goal positions.
  PlanResult plan(const Costmap& costmap, const Eigen::Vector2d& start_map, const Eigen::Vector2d& goal_map);
  const AStarParams& params() const { return p_; }

 private:
  struct Workspace;
  struct SearchOutcome {
    PlanStatus status;
    double cost;
    std::uint64_t expansions;
  };
  SearchOutcome search(std::uint32_t start_index, std::uint32_t goal_index, const Eigen::Vector2i& goal);
  AStarParams p_;
  std::unique_ptr<Workspace> ws_;
};

}  // namespace slamnav::planning
