#include "slamnav/slam/MapSession.h"

#include "Slam2DSession.h"

namespace slamnav::slam {

std::unique_ptr<MapSession> makeLidar2DSession(const MapConfig& cfg, const std::string& out_dir) {
  return std::make_unique<Slam2DSession>(cfg, out_dir);
}

}  // namespace slamnav::slam
