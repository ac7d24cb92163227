#include "RosMapReader.h"

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/serialization/CArchive.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "slamnav/common/Error.h"

namespace slamnav::sim {
namespace {

using common::InputError;

struct RosMapYaml {
  std::string image;
  double resolution = 0;
  double origin[3] = {0, 0, 0};
  bool negate = false;
  double occupied_thresh = 0.65, free_thresh = 0.196;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\"'"), e = s.find_last_not_of(" \t\r\"'");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

double number(const std::string& file, size_t line, const std::string& key, const std::string& v) {
  try {
    size_t used = 0;
    const double d = std::stod(v, &used);
    if (used == v.size()) return d;
  } catch (const std::exception&) {
  }
  throw InputError(file, line, key + ": expected a number, got '" + v + "'");
}

void parseOrigin(const std::string& file, size_t line, const std::string& v, double out[3]) {
  std::string inner = trim(v);
  if (inner.size() < 2 || inner.front() != '[' || inner.back() != ']')
    throw InputError(file, line, "origin: expected [x, y, yaw]");
  std::stringstream ss(inner.substr(1, inner.size() - 2));
  std::string item;
  int n = 0;
  while (std::getline(ss, item, ',')) {
    if (n == 3) throw InputError(file, line, "origin: expected 3 numbers");
    out[n++] = number(file, line, "origin", trim(item));
  }
  if (n != 3) throw InputError(file, line, "origin: expected 3 numbers");
}

RosMapYaml parseYaml(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, InputError::kNoRecord, "cannot open map file");
  RosMapYaml y;
  std::string text;
  for (size_t line = 1; std::getline(in, text); ++line) {
    text = text.substr(0, text.find('#'));
    if (trim(text).empty()) continue;
    const auto colon = text.find(':');
    if (colon == std::string::npos) throw InputError(path, line, "expected 'key: value'");
    const std::string key = trim(text.substr(0, colon)), v = trim(text.substr(colon + 1));
    if (key == "image") y.image = v;
    else if (key == "resolution") y.resolution = number(path, line, key, v);
    else if (key == "origin") parseOrigin(path, line, v, y.origin);
    else if (key == "negate") y.negate = number(path, line, key, v) != 0;
    else if (key == "occupied_thresh") y.occupied_thresh = number(path, line, key, v);
    else if (key == "free_thresh") y.free_thresh = number(path, line, key, v);
    else if (key == "mode") {
      if (v != "trinary") throw InputError(path, line, "mode: only 'trinary' is supported");
    } else
      throw InputError(path, line, "unknown key '" + key + "'");
  }
  if (y.image.empty()) throw InputError(path, InputError::kNoRecord, "missing key 'image'");
  if (!(y.resolution > 0)) throw InputError(path, InputError::kNoRecord, "resolution must be > 0");
  if (y.origin[2] != 0) throw InputError(path, InputError::kNoRecord, "origin: a rotated map (yaw != 0) is not supported");
  return y;
}

mrpt::maps::COccupancyGridMap2D readRosMap(const std::string& yaml_path) {
  const RosMapYaml y = parseYaml(yaml_path);
  const auto image_path = std::filesystem::path(yaml_path).parent_path() / y.image;
  const cv::Mat img = cv::imread(image_path.string(), cv::IMREAD_GRAYSCALE);
  if (img.empty()) throw InputError(image_path.string(), InputError::kNoRecord, "cannot read map image");
  mrpt::maps::COccupancyGridMap2D grid;
  const double x0 = y.origin[0], y0 = y.origin[1], r = y.resolution;
  grid.setSize(x0, x0 + img.cols * r, y0, y0 + img.rows * r, static_cast<float>(r), 0.5f);
  const int nx = std::min<int>(img.cols, grid.getSizeX()), ny = std::min<int>(img.rows, grid.getSizeY());
  for (int row = 0; row < ny; ++row)
    for (int col = 0; col < nx; ++col) {
      const double pix = img.at<unsigned char>(row, col) / 255.0;
      const double occ = y.negate ? pix : 1.0 - pix;  // ROS map_server: dark = occupied
      const float free_p = occ > y.occupied_thresh ? 0.0f : (occ < y.free_thresh ? 1.0f : 0.5f);
      grid.setCell(col, img.rows - 1 - row, free_p);  // image row 0 is the top (max y)
    }
  return grid;
}

mrpt::maps::COccupancyGridMap2D readGridmap(const std::string& path) {
  mrpt::io::CFileGZInputStream f;
  if (!f.open(path)) throw InputError(path, InputError::kNoRecord, "cannot open gridmap");
  mrpt::maps::COccupancyGridMap2D grid;
  try {
    auto arch = mrpt::serialization::archiveFrom(f);
    arch >> grid;
  } catch (const std::exception& e) {
    throw InputError(path, 0, std::string("not a serialised COccupancyGridMap2D: ") + e.what());
  }
  return grid;
}

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

mrpt::maps::COccupancyGridMap2D readGridFile(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path, InputError::kNoRecord, "map file not found");
  if (endsWith(path, ".yaml") || endsWith(path, ".yml")) return readRosMap(path);
  if (endsWith(path, ".gridmap") || endsWith(path, ".gridmap.gz")) return readGridmap(path);
  throw InputError(path, InputError::kNoRecord, "unknown map format (expected .yaml, .gridmap or .gridmap.gz)");
}

}  // namespace slamnav::sim
