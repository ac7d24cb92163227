#include "slamnav/control/CriticFactory.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "slamnav/control/critics/ClearanceCritic.h"
#include "slamnav/control/critics/GoalDistanceCritic.h"
#include "slamnav/control/critics/PathDistanceCritic.h"
#include "slamnav/control/critics/SmoothnessCritic.h"
#include "slamnav/control/critics/SpeedCritic.h"

namespace slamnav::control {

namespace {
std::vector<std::string> split(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}
}  // namespace

std::vector<std::string> knownCriticNames() {
  return {"goal_distance", "path_distance", "clearance", "speed", "smoothness"};
}

void CriticParams::validate() const {
  const auto known = knownCriticNames();
  const auto names = split(critics);
  if (names.empty()) throw config::InvalidParam("critics", "needs at least one critic");
  for (const auto& n : names)
    if (std::find(known.begin(), known.end(), n) == known.end())
      throw config::InvalidParam("critics", "unknown critic '" + n +
                                                "' (known: goal_distance path_distance clearance speed smoothness)");
}

CriticList makeCritics(const CriticParams& p) {
  CriticList out;
  for (const auto& n : split(p.critics)) {
    if (n == "goal_distance") out.push_back(std::make_unique<GoalDistanceCritic>(p.goal_distance_weight, p.lookahead_m, p.forward_point_m,
                                                         p.goal_distance_metric == "grid"));
    else if (n == "path_distance")
      out.push_back(std::make_unique<PathDistanceCritic>(p.path_distance_weight, p.lookahead_m, p.path_distance_scale_m));
    else if (n == "clearance") out.push_back(std::make_unique<ClearanceCritic>(p.clearance_weight));
    else if (n == "speed") out.push_back(std::make_unique<SpeedCritic>(p.speed_weight));
    else if (n == "smoothness") out.push_back(std::make_unique<SmoothnessCritic>(p.smoothness_weight));
    else throw std::invalid_argument("unknown critic '" + n + "'");
  }
  return out;
}

}  // namespace slamnav::control
