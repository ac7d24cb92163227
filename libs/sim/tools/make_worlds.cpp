// Draws the scenario worlds of maps/worlds/ (ROS map_server PNG + YAML),
// deterministically: `slamnav_make_worlds <out_dir>`. Re-run after editing.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Error.h"

namespace {

constexpr double kRes = 0.05;

// A map being drawn, in metres with (0,0) at the lower-left corner.
struct Drawing {
  cv::Mat img;  // 254 = free, 0 = occupied, 205 = unknown (ROS conventions)
  Drawing(double w_m, double h_m) : img(int(h_m / kRes + 0.5), int(w_m / kRes + 0.5), CV_8UC1, cv::Scalar(254)) {}
  double width() const { return img.cols * kRes; }
  double height() const { return img.rows * kRes; }
  cv::Point px(double x, double y) const { return {int(x / kRes + 0.5), img.rows - int(y / kRes + 0.5)}; }
  void box(double x0, double y0, double x1, double y1, int value = 0) {
    cv::rectangle(img, px(x0, y1), px(x1, y0) - cv::Point(1, 1), cv::Scalar(value), cv::FILLED);
  }
  /// A wall of thickness t along x or y, ending exactly at its end points.
  void wall(double x0, double y0, double x1, double y1, double t = 0.1) {
    const bool along_x = std::abs(y1 - y0) < std::abs(x1 - x0);
    const double hx = along_x ? 0 : t / 2, hy = along_x ? t / 2 : 0;
    box(std::min(x0, x1) - hx, std::min(y0, y1) - hy, std::max(x0, x1) + hx, std::max(y0, y1) + hy);
  }
  void border(double t = 0.1) {
    box(0, 0, width(), t), box(0, height() - t, width(), height());
    box(0, 0, t, height()), box(width() - t, 0, width(), height());
  }
  void disc(double x, double y, double r) { cv::circle(img, px(x, y), int(r / kRes), cv::Scalar(0), cv::FILLED); }
};

void save(const Drawing& d, const std::string& dir, const std::string& name) {
  std::vector<unsigned char> png;
  cv::imencode(".png", d.img, png);
  slamnav::common::writeFileAtomically(dir + "/" + name + ".png", std::string(png.begin(), png.end()));
  char yaml[512];
  std::snprintf(yaml, sizeof yaml,
                "image: %s.png\nresolution: %.3f\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\n"
                "free_thresh: 0.196\n",
                name.c_str(), kRes);
  slamnav::common::writeFileAtomically(dir + "/" + name + ".yaml", yaml);
  std::printf("%s: %d x %d cells\n", name.c_str(), d.img.cols, d.img.rows);
}

// 20 x 20 m room, nothing inside.
Drawing openSpace() {
  Drawing d(20, 20);
  d.border();
  return d;
}

// 30 x 20 m office: a central corridor (y 9..11) with rooms on both sides,
// each with a 1 m door; one closed storeroom (no door) for the unreachable goal.
Drawing office() {
  Drawing d(30, 20);
  d.border();
  d.wall(0, 9, 30, 9), d.wall(0, 11, 30, 11);
  for (double x = 6; x < 30; x += 6) d.wall(x, 0, x, 9), d.wall(x, 11, x, 20);
  // Doors: 1 m gaps in the corridor walls, one per room (storeroom at x 24..30, y 11..20 has none).
  for (double x = 0; x < 30; x += 6) {
    d.box(x + 2.5, 8.9, x + 3.5, 9.1, 254);
    if (x != 24) d.box(x + 2.5, 10.9, x + 3.5, 11.1, 254);
  }
  for (double x = 1.0; x < 5; x += 1.5) d.box(x, 1, x + 0.6, 2.2);   // desks, room 1
  d.box(13, 14, 17, 15.5);                                            // meeting table
  return d;
}

// 12 x 8 m: a wall across x = 6 with one door 0.6 m wide (robot 0.5 m wide).
Drawing door() {
  Drawing d(12, 8);
  d.border();
  d.wall(6, 0, 6, 3.7), d.wall(6, 4.3, 6, 8);
  return d;
}

// 20 x 14 m: a U opening toward the start, the goal straight behind it.
Drawing uTrap() {
  Drawing d(20, 14);
  d.border();
  d.wall(8, 3, 12, 3, 0.2), d.wall(8, 11, 12, 11, 0.2), d.wall(12, 3, 12, 11, 0.2);
  return d;
}

// 30 x 24 m warehouse: shelf rows with aisles, plus seeded random boxes.
Drawing warehouse() {
  Drawing d(30, 24);
  d.border();
  for (double y = 3; y < 20; y += 4) {
    d.box(3, y, 12, y + 1.2), d.box(15, y, 26, y + 1.2);
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(1, 29), uy(1, 23), us(0.3, 0.8);
  for (int i = 0; i < 40; ++i) {
    const double x = ux(rng), y = uy(rng), s = us(rng);
    if (std::hypot(x - 1.5, y - 1.5) < 2 || std::hypot(x - 28, y - 22) < 2) continue;  // keep start/goal areas
    d.box(x, y, x + s, y + s);
  }
  // A pocket of clutter around (20.5, 2.1) for the goal-in-clutter scenario.
  d.box(19.2, 1.2, 19.6, 3.0), d.box(21.4, 1.2, 21.8, 2.6), d.box(19.6, 2.9, 20.9, 3.3);
  return d;
}

// 24 x 18 m serpentine: five 22 m corridors joined at alternating ends (>100 m route).
Drawing serpentine() {
  Drawing d(24, 18);
  d.border();
  for (int i = 1; i < 5; ++i) {
    const double y = i * 3.6;
    if (i % 2) d.wall(0, y, 22, y); else d.wall(2, y, 24, y);
  }
  return d;
}

// 20 x 14 m: two routes from west to east, a short one through a door in the
// middle wall (x = 10, y 6..8) and a long one around the south end.
Drawing twoRoutes() {
  Drawing d(20, 14);
  d.border();
  d.wall(10, 2, 10, 6), d.wall(10, 8, 10, 14);
  d.wall(4, 2, 16, 2);
  return d;
}

// 100 x 100 m (2000 x 2000 cells): city blocks with streets, some walls inside.
Drawing largeCampus() {
  Drawing d(100, 100);
  d.border();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (double x = 4; x < 96; x += 16)
    for (double y = 4; y < 96; y += 16) {
      if (u(rng) < 0.15) continue;  // a plaza
      d.box(x, y, x + 10 + 2 * u(rng), y + 10 + 2 * u(rng));
    }
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc != 2) throw slamnav::common::UsageError("usage: slamnav_make_worlds <out_dir>");
    const std::string dir = argv[1];
    slamnav::common::ensureDirectory(dir);
    const std::vector<std::pair<std::string, std::function<Drawing()>>> worlds = {
        {"open_space", openSpace}, {"office", office},         {"door", door},
        {"u_trap", uTrap},         {"warehouse", warehouse},   {"serpentine", serpentine},
        {"two_routes", twoRoutes}, {"large_campus", largeCampus}};
    for (const auto& [name, draw] : worlds) save(draw(), dir, name);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "slamnav_make_worlds: %s\n", e.what());
    return 1;
  }
}
