#include "slamnav/mapping/PriorMap.h"

#include "slamnav/common/Error.h"
#include "slamnav/mapping/GridMapFile.h"
#include "slamnav/mapping/RosMapFile.h"

namespace slamnav::mapping {

namespace {
bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}
}  // namespace

std::shared_ptr<mrpt::maps::COccupancyGridMap2D> loadPriorMap(const std::string& path) {
  if (endsWith(path, ".gridmap") || endsWith(path, ".gridmap.gz")) return readGridMapFile(path);
  if (endsWith(path, ".yaml") || endsWith(path, ".yml")) return readRosMap(path);
  throw common::InputError(path, common::InputError::kNoRecord,
                           "unknown map format (expected .gridmap, .gridmap.gz or a ROS map .yaml)");
}

}  // namespace slamnav::mapping
