#include "slamnav/slam/MapSession.h"

#include "Slam2DSession.h"

namespace slamnav::slam {

common::Json reportHeader(const std::string& pipeline, const RunInfo& info) {
  common::Json j = common::Json::object();
  j["pipeline"] = pipeline;
  j["input"] = info.input;
  j["format"] = info.format;
  j["complete"] = info.complete;
  j["stop_reason"] = info.stop_reason;
  return j;
}

std::unique_ptr<MapSession> makeLidar2DSession(const MapConfig& cfg, const std::string& out_dir) {
  return std::make_unique<Slam2DSession>(cfg, out_dir);
}

}  // namespace slamnav::slam
