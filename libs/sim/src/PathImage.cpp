#include "PathImage.h"

#include <mrpt/maps/COccupancyGridMap2D.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Error.h"
#include "slamnav/sim/WorldMap.h"

namespace slamnav::sim {
namespace {

struct Canvas {
  cv::Mat img;
  const WorldMap& world;
  int scale;
  cv::Point px(const Eigen::Vector2d& p) const {
    const auto& g = world.grid();
    const double cx = (p.x() - g.getXMin()) / g.getResolution(), cy = (p.y() - g.getYMin()) / g.getResolution();
    return {static_cast<int>(cx * scale), static_cast<int>((world.sizeY() - cy) * scale)};
  }
  void polyline(const std::vector<Eigen::Vector2d>& pts, const cv::Scalar& color, int thickness) {
    std::vector<cv::Point> p;
    for (const auto& q : pts) p.push_back(px(q));
    if (p.size() > 1) cv::polylines(img, p, false, color, thickness, cv::LINE_AA);
  }
};

cv::Mat mapImage(const WorldMap& world, int scale) {
  cv::Mat img(world.sizeY(), world.sizeX(), CV_8UC3);
  for (int y = 0; y < world.sizeY(); ++y)
    for (int x = 0; x < world.sizeX(); ++x) {
      const auto v = static_cast<unsigned char>(255 * world.grid().getCell(x, y));
      img.at<cv::Vec3b>(world.sizeY() - 1 - y, x) = {v, v, v};
    }
  if (scale > 1) cv::resize(img, img, {}, scale, scale, cv::INTER_NEAREST);
  return img;
}

}  // namespace

void writePathImage(const std::string& path, const WorldMap& world, const PathDrawing& d) {
  const int scale = std::max(1, 800 / std::max(world.sizeX(), world.sizeY()));
  Canvas c{mapImage(world, scale), world, scale};
  const int thick = std::max(1, std::max(world.sizeX(), world.sizeY()) * scale / 600);
  for (const auto& s : d.obstacles) {
    if (s.isCircle()) {
      cv::circle(c.img, c.px(s.center()), std::max(1, static_cast<int>(s.radius() / world.resolution() * scale)),
                 {0, 140, 255}, thick, cv::LINE_AA);
    } else {
      auto v = s.vertices();
      v.push_back(v.front());
      c.polyline(v, {0, 140, 255}, thick);
    }
  }
  c.polyline(d.reference, {0, 170, 0}, thick);      // green: grid-optimal reference
  c.polyline(d.believed, {255, 120, 0}, thick);     // blue: pose the navigator was given
  c.polyline(d.driven, {0, 0, 220}, thick);         // red: ground truth
  for (const auto& g : d.goals) cv::drawMarker(c.img, c.px(g), {200, 0, 200}, cv::MARKER_CROSS, 8 * thick, thick);
  for (const auto& p : d.collisions) cv::circle(c.img, c.px(p), 3 * thick, {0, 0, 0}, thick);
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", c.img, png)) throw common::Error(path + ": PNG encoding failed");
  common::writeFileAtomically(path, std::string(png.begin(), png.end()));
}

}  // namespace slamnav::sim
