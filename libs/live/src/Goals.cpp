#include "slamnav/live/Goals.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "slamnav/common/Error.h"
#include "slamnav/sim/WorldMap.h"

namespace slamnav::live {
namespace {

/// Numbers separated by `sep` (or whitespace when sep is ' '); nullopt when any is malformed.
std::optional<std::vector<double>> numbers(const std::string& text, char sep) {
  std::vector<double> v;
  std::string s = text;
  if (sep != ' ')
    for (auto& c : s) c = c == sep ? ' ' : c;
  std::istringstream in(s);
  for (std::string tok; in >> tok;) {
    char* end = nullptr;
    const double x = std::strtod(tok.c_str(), &end);
    if (end != tok.c_str() + tok.size() || !std::isfinite(x)) return std::nullopt;
    v.push_back(x);
  }
  return v;
}

constexpr double kDeg = M_PI / 180.0;

}  // namespace

common::Pose2 parsePose(const std::string& text, const std::string& option) {
  const auto v = numbers(text, ',');
  if (!v || v->size() != 3)
    throw common::UsageError("live: --" + option + " expects x,y,yaw_deg (metres, degrees), got '" + text + "'");
  return common::Pose2((*v)[0], (*v)[1], (*v)[2] * kDeg);
}

LiveGoal parseGoal(const std::string& text) {
  const auto v = numbers(text, ',');
  if (!v || v->size() < 2 || v->size() > 3)
    throw common::UsageError("live: --goal expects x,y or x,y,yaw_deg (metres, degrees), got '" + text + "'");
  LiveGoal g{(*v)[0], (*v)[1], std::nullopt, "--goal " + text};
  if (v->size() == 3) g.yaw_rad = common::wrapAngle((*v)[2] * kDeg);
  return g;
}

std::vector<LiveGoal> loadGoalsFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw common::InputError(path, common::InputError::kNoRecord, "cannot open the goals file");
  std::vector<LiveGoal> goals;
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    const auto hash = line.find('#');
    const std::string body = line.substr(0, hash);
    if (body.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto v = numbers(body, ' ');
    const std::string where = path + ":" + std::to_string(n);
    if (!v || v->size() < 2 || v->size() > 3)
      throw common::InputError(where, common::InputError::kNoRecord,
                               "expected 'x y [yaw_deg]' (metres, degrees), got '" + body + "'");
    LiveGoal g{(*v)[0], (*v)[1], std::nullopt, where};
    if (v->size() == 3) g.yaw_rad = common::wrapAngle((*v)[2] * kDeg);
    goals.push_back(g);
  }
  if (goals.empty()) throw common::InputError(path, common::InputError::kNoRecord, "no goal in the goals file");
  return goals;
}

std::shared_ptr<const sim::WorldMap> loadPriorMap(const std::string& path) {
  namespace fs = std::filesystem;
  std::string file = path;
  if (fs::is_directory(path)) {
    file.clear();
    for (const char* name : {"map.gridmap.gz", "map.gridmap", "map.yaml"})
      if (fs::exists(fs::path(path) / name)) {
        file = (fs::path(path) / name).string();
        break;
      }
    if (file.empty())
      throw common::InputError(path, common::InputError::kNoRecord,
                               "folder without map.gridmap.gz / map.gridmap / map.yaml (not a slamnav map output)");
  } else if (!fs::exists(path)) {
    throw common::InputError(path, common::InputError::kNoRecord, "map not found");
  }
  return std::make_shared<const sim::WorldMap>(sim::WorldMap::load(file));
}

}  // namespace slamnav::live
