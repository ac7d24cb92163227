// Private: the flat map_server YAML ("key: value" lines, origin as a list).
#pragma once

#include <array>
#include <string>

namespace slamnav::mapping::detail {

struct RosMapYaml {
  std::string image;  ///< as written (relative to the YAML's folder unless absolute)
  double resolution = 0;
  std::array<double, 3> origin = {0, 0, 0};
  int negate = 0;
  double occupied_thresh = 0.65, free_thresh = 0.196;
  std::string mode = "trinary";
};

/// Throws common::InputError(name, ...) naming the line and key at fault.
RosMapYaml parseRosMapYaml(const std::string& text, const std::string& name);

std::string formatRosMapYaml(const RosMapYaml& y);

}  // namespace slamnav::mapping::detail
