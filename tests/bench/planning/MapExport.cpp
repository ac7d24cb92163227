#include "MapExport.h"

#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "slamnav/common/AtomicFile.h"

namespace slamnav::bench {

void writeRosMap(const planning::OccupancyGrid& grid, const std::string& base_path) {
  const auto& g = grid.geometry;
  cv::Mat img(g.height, g.width, CV_8UC1);
  for (int y = 0; y < g.height; ++y)  // image rows go down, map y goes up
    for (int x = 0; x < g.width; ++x) {
      const int v = grid.at(x, y);
      img.at<std::uint8_t>(g.height - 1 - y, x) = v < 0 ? 205 : (v >= 65 ? 0 : 254);
    }
  const std::string png = base_path + ".png";
  cv::imwrite(png, img, {cv::IMWRITE_PNG_COMPRESSION, 9});
  const std::string name = png.substr(png.find_last_of('/') + 1);
  std::ostringstream yaml;
  yaml << "image: " << name << "\nmode: trinary\nresolution: " << g.resolution_m << "\norigin: [" << g.origin_x_m
       << ", " << g.origin_y_m << ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.25\n";
  common::writeFileAtomically(base_path + ".yaml", yaml.str());
}

}  // namespace slamnav::bench
