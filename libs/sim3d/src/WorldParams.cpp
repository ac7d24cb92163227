#include "slamnav/sim3d/WorldParams.h"

#include <cmath>
#include <random>
#include <string>

namespace slamnav::sim3d {

namespace {
constexpr double kDeg = M_PI / 180;

void checkGroups(const std::vector<double>& v, std::size_t n, const char* key, const char* what) {
  if (v.size() % n != 0)
    throw config::InvalidParam(key, "needs groups of " + std::to_string(n) + " numbers (" + what + "), got " +
                                        std::to_string(v.size()));
}
}  // namespace

void WorldParams::validate() const {
  checkGroups(boxes, 7, "boxes", "cx cy size_x size_y z_min z_max yaw_deg");
  checkGroups(cylinders, 5, "cylinders", "cx cy radius z_min z_max");
  checkGroups(box_rows, 8, "box_rows", "x0 y0 x1 y1 count size_along size_across height");
  checkGroups(cylinder_rows, 7, "cylinder_rows", "x0 y0 x1 y1 count radius height");
  checkGroups(clutter_areas, 4, "clutter_areas", "x_min y_min x_max y_max");
  for (std::size_t i = 0; i < boxes.size(); i += 7)
    if (boxes[i + 2] <= 0 || boxes[i + 3] <= 0 || boxes[i + 5] <= boxes[i + 4])
      throw config::InvalidParam("boxes", "box " + std::to_string(i / 7) + ": sizes must be > 0 and z_max > z_min");
  for (std::size_t i = 0; i < cylinders.size(); i += 5)
    if (cylinders[i + 2] <= 0 || cylinders[i + 4] <= cylinders[i + 3])
      throw config::InvalidParam("cylinders", "cylinder " + std::to_string(i / 5) + ": radius must be > 0 and z_max > z_min");
  for (std::size_t i = 0; i < box_rows.size(); i += 8)
    if (box_rows[i + 4] < 1 || box_rows[i + 5] <= 0 || box_rows[i + 6] <= 0 || box_rows[i + 7] <= 0)
      throw config::InvalidParam("box_rows", "row " + std::to_string(i / 8) + ": count >= 1 and sizes > 0");
  for (std::size_t i = 0; i < cylinder_rows.size(); i += 7)
    if (cylinder_rows[i + 4] < 1 || cylinder_rows[i + 5] <= 0 || cylinder_rows[i + 6] <= 0)
      throw config::InvalidParam("cylinder_rows", "row " + std::to_string(i / 7) + ": count >= 1 and sizes > 0");
}

World buildWorld(const WorldParams& p, std::uint64_t seed, const std::vector<Eigen::Vector2d>& path_xy) {
  const auto br = std::uint8_t(p.box_reflectivity), cr = std::uint8_t(p.cylinder_reflectivity);
  std::vector<Box> boxes;
  std::vector<Cylinder> cyls;
  const double g = p.ground_z_m;
  for (std::size_t i = 0; i < p.boxes.size(); i += 7) {
    const double* b = &p.boxes[i];
    boxes.push_back({{b[0], b[1]}, {b[2] / 2, b[3] / 2}, g + b[4], g + b[5], b[6] * kDeg, br});
  }
  for (std::size_t i = 0; i < p.cylinders.size(); i += 5) {
    const double* c = &p.cylinders[i];
    cyls.push_back({{c[0], c[1]}, c[2], g + c[3], g + c[4], cr});
  }
  auto along = [](const double* r, int n, int k) {
    const double a = n == 1 ? 0.5 : double(k) / (n - 1);
    return Eigen::Vector2d(r[0] + a * (r[2] - r[0]), r[1] + a * (r[3] - r[1]));
  };
  for (std::size_t i = 0; i < p.box_rows.size(); i += 8) {
    const double* r = &p.box_rows[i];
    const int n = int(r[4]);
    const double yaw = std::atan2(r[3] - r[1], r[2] - r[0]);
    for (int k = 0; k < n; ++k) boxes.push_back({along(r, n, k), {r[5] / 2, r[6] / 2}, g, g + r[7], yaw, br});
  }
  for (std::size_t i = 0; i < p.cylinder_rows.size(); i += 7) {
    const double* r = &p.cylinder_rows[i];
    const int n = int(r[4]);
    for (int k = 0; k < n; ++k) cyls.push_back({along(r, n, k), r[5], g, g + r[6], cr});
  }
  std::mt19937_64 rng(seed ^ 0xC1A77E5ull);
  std::uniform_real_distribution<double> u(0, 1);
  for (std::size_t i = 0; i < p.clutter_areas.size(); i += 4) {
    const double* a = &p.clutter_areas[i];
    for (int k = 0; k < p.clutter_per_area; ++k) {
      const Eigen::Vector2d c(a[0] + u(rng) * (a[2] - a[0]), a[1] + u(rng) * (a[3] - a[1]));
      const bool box = u(rng) < 0.5;
      const double r1 = u(rng), r2 = u(rng), r3 = u(rng), r4 = u(rng);  // drawn even when rejected: same world for a seed
      bool clear = true;
      for (const auto& q : path_xy) clear = clear && (q - c).norm() >= p.clutter_clearance_m + 1.0;
      if (!clear) continue;
      if (box)
        boxes.push_back({c, {0.2 + 0.8 * r1, 0.2 + 0.8 * r2}, g, g + 0.3 + 1.5 * r3, r4 * M_PI, br});
      else
        cyls.push_back({c, 0.05 + 0.3 * r1, g, g + 0.5 + 3 * r2, cr});
    }
  }
  std::vector<Plane> planes{{Eigen::Vector3d::UnitZ(), g, std::uint8_t(p.ground_reflectivity)}};
  return World(std::move(boxes), std::move(cyls), std::move(planes), p.cell_size_m);
}

}  // namespace slamnav::sim3d
