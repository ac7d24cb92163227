#include "slamnav/mapping/RosMapFile.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <type_traits>
#include <vector>

#include "RosMapYaml.h"
#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Error.h"
#include "slamnav/mapping/GridMapStats.h"

namespace slamnav::mapping {

namespace fs = std::filesystem;
using common::InputError;

std::string writeRosMap(const std::string& yaml_path, const mrpt::maps::COccupancyGridMap2D& grid,
                        const OccupancyThresholds& thresholds) {
  const std::string png_path = fs::path(yaml_path).replace_extension(".png").string();
  const int w = int(grid.getSizeX()), h = int(grid.getSizeY());
  // The pixel of every possible cell value (its log-odds integer), classified
  // once: the same pixels as classifying getCell(cx, cy) cell by cell.
  using Cell = mrpt::maps::COccupancyGridMap2D::cellType;
  using UCell = std::make_unsigned_t<Cell>;
  constexpr std::size_t kValues = std::size_t(1) << (8 * sizeof(Cell));
  std::vector<uchar> pixel(kValues);
  for (std::size_t v = 0; v < kValues; ++v) switch (classifyCell(grid.l2p(Cell(UCell(v))), thresholds)) {
      case CellClass::Occupied: pixel[v] = 0; break;
      case CellClass::Free: pixel[v] = 254; break;
      case CellClass::Unknown: pixel[v] = 205; break;
    }
  cv::Mat img(h, w, CV_8UC1);
  for (int cy = 0; cy < h; ++cy) {
    uchar* row = img.ptr<uchar>(h - 1 - cy);  // image row 0 is the top: the largest y
    const Cell* cells = grid.getRow(cy);
    for (int cx = 0; cx < w; ++cx) row[cx] = pixel[UCell(cells[cx])];
  }
  std::vector<uchar> png;
  // Three grey levels in long runs: zlib's RLE strategy at level 1 (OpenCV's
  // default level 1 with the default strategy costs more and is larger here).
  const std::vector<int> png_params = {cv::IMWRITE_PNG_COMPRESSION, 1, cv::IMWRITE_PNG_STRATEGY,
                                       cv::IMWRITE_PNG_STRATEGY_RLE};
  if (!cv::imencode(".png", img, png, png_params)) throw common::Error(png_path + ": cannot encode PNG");
  common::writeFileAtomically(png_path, std::string(png.begin(), png.end()));

  detail::RosMapYaml y;
  y.image = fs::path(png_path).filename().string();
  y.resolution = grid.getResolution();
  y.origin = {grid.getXMin(), grid.getYMin(), 0.0};
  y.occupied_thresh = thresholds.occupied;
  y.free_thresh = thresholds.free;
  common::writeFileAtomically(yaml_path, detail::formatRosMapYaml(y));
  return png_path;
}

namespace {
std::string readText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, InputError::kNoRecord, "cannot open map YAML");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// map_server: colour images are averaged over their colour channels.
cv::Mat grey(const cv::Mat& img, const std::string& path) {
  if (img.depth() != CV_8U) throw InputError(path, InputError::kNoRecord, "only 8-bit map images are supported");
  if (img.channels() == 1) return img;
  std::vector<cv::Mat> ch;
  cv::split(img, ch);
  const int colours = img.channels() == 4 ? 3 : img.channels();
  cv::Mat sum = cv::Mat::zeros(img.size(), CV_32F);
  for (int i = 0; i < colours; ++i) cv::accumulate(ch[i], sum);
  cv::Mat out;
  sum.convertTo(out, CV_8U, 1.0 / colours);
  return out;
}

// p(free) of a pixel following map_server's trinary / scale modes.
float cellValue(uchar pixel, const detail::RosMapYaml& y) {
  const double occ = y.negate ? pixel / 255.0 : (255 - pixel) / 255.0;
  if (occ > y.occupied_thresh) return 0.0f;
  if (occ < y.free_thresh) return 1.0f;
  if (y.mode == "trinary") return 0.5f;
  return float(1.0 - (occ - y.free_thresh) / (y.occupied_thresh - y.free_thresh));
}
}  // namespace

namespace {
// MRPT grid cells sit on multiples of the resolution (setSize snaps the bounds),
// so the image is sampled at the centre of every lattice cell: an origin off the
// lattice is kept to within half a cell per cell instead of shifting the map.
std::shared_ptr<mrpt::maps::COccupancyGridMap2D> gridFromImage(const cv::Mat& img, const detail::RosMapYaml& y) {
  const double res = y.resolution, x0 = y.origin[0], y0 = y.origin[1];
  auto lattice = [&](double v, bool up) { return res * (up ? std::ceil(v / res - 1e-6) : std::floor(v / res + 1e-6)); };
  auto grid = std::make_shared<mrpt::maps::COccupancyGridMap2D>(
      float(lattice(x0, false)), float(lattice(x0 + img.cols * res, true)), float(lattice(y0, false)),
      float(lattice(y0 + img.rows * res, true)), float(res));
  for (int cy = 0; cy < int(grid->getSizeY()); ++cy) {
    const int row = img.rows - 1 - int(std::floor((grid->idx2y(cy) - y0) / res));  // row 0 is the top
    if (row < 0 || row >= img.rows) continue;
    const uchar* pixels = img.ptr<uchar>(row);
    for (int cx = 0; cx < int(grid->getSizeX()); ++cx) {
      const int col = int(std::floor((grid->idx2x(cx) - x0) / res));
      if (col >= 0 && col < img.cols) grid->setCell(cx, cy, cellValue(pixels[col], y));
    }
  }
  return grid;
}
}  // namespace

std::shared_ptr<mrpt::maps::COccupancyGridMap2D> readRosMap(const std::string& yaml_path) {
  const detail::RosMapYaml y = detail::parseRosMapYaml(readText(yaml_path), yaml_path);
  fs::path image = y.image;
  if (image.is_relative()) image = fs::path(yaml_path).parent_path() / image;
  const cv::Mat raw = cv::imread(image.string(), cv::IMREAD_UNCHANGED);
  if (raw.empty())
    throw InputError(yaml_path, InputError::kNoRecord, "key 'image': cannot read '" + image.string() + "'");
  const cv::Mat img = grey(raw, image.string());
  return gridFromImage(img, y);
}

}  // namespace slamnav::mapping
