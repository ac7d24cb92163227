// A room maze: walls on a regular pitch, doors from a random spanning tree
// (so every room is reachable) plus a few extra doors, boxes as furniture.
// Uses its own SplitMix64 so the map is identical on every platform.
#include "OfficeMap.h"

#include <algorithm>
#include <vector>

namespace slamnav::bench {

namespace {
struct SplitMix64 {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
};

void fillRect(planning::OccupancyGrid& g, int x0, int y0, int x1, int y1, std::int8_t v) {
  for (int y = std::max(0, y0); y < std::min(g.geometry.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(g.geometry.width, x1); ++x) g.at(x, y) = v;
}
}  // namespace

planning::OccupancyGrid makeOfficeMap(const OfficeMapSpec& spec) {
  planning::GridGeometry geo;
  geo.width = geo.height = spec.cells;
  geo.resolution_m = spec.resolution_m;
  planning::OccupancyGrid g(geo, planning::OccupancyGrid::kFree);
  SplitMix64 rng{spec.seed};
  const int pitch = static_cast<int>(spec.room_m / spec.resolution_m);
  const int wall = std::max(1, static_cast<int>(spec.wall_m / spec.resolution_m));
  const int door = static_cast<int>(spec.door_m / spec.resolution_m);
  const int rooms = spec.cells / pitch;
  const auto occ = planning::OccupancyGrid::kOccupied;
  for (int k = 0; k <= rooms; ++k) {  // the wall grid, outer walls included
    const int p = std::min(k * pitch, spec.cells - wall);
    fillRect(g, p, 0, p + wall, spec.cells, occ);
    fillRect(g, 0, p, spec.cells, p + wall, occ);
  }
  // Doors: randomised DFS spanning tree over rooms, then extra doors.
  const auto openDoor = [&](int rx, int ry, bool east) {
    const int off = wall + 10 + rng.below(pitch - 2 * wall - door - 20);
    if (east) fillRect(g, (rx + 1) * pitch, ry * pitch + off, (rx + 1) * pitch + wall, ry * pitch + off + door, 0);
    else fillRect(g, rx * pitch + off, (ry + 1) * pitch, rx * pitch + off + door, (ry + 1) * pitch + wall, 0);
  };
  std::vector<char> seen(rooms * rooms, 0);
  std::vector<int> stack{0};
  seen[0] = 1;
  while (!stack.empty()) {
    const int r = stack.back(), rx = r % rooms, ry = r / rooms;
    std::vector<int> next;
    if (rx + 1 < rooms && !seen[r + 1]) next.push_back(r + 1);
    if (rx > 0 && !seen[r - 1]) next.push_back(r - 1);
    if (ry + 1 < rooms && !seen[r + rooms]) next.push_back(r + rooms);
    if (ry > 0 && !seen[r - rooms]) next.push_back(r - rooms);
    if (next.empty()) { stack.pop_back(); continue; }
    const int n = next[rng.below(static_cast<int>(next.size()))];
    const int lo = std::min(r, n);
    openDoor(lo % rooms, lo / rooms, std::abs(n - r) == 1);
    seen[n] = 1;
    stack.push_back(n);
  }
  const int extra = static_cast<int>(spec.extra_door_fraction * 2 * rooms * (rooms - 1));
  for (int i = 0; i < extra; ++i) {
    const bool east = rng.below(2);
    const int rx = rng.below(east ? rooms - 1 : rooms), ry = rng.below(east ? rooms : rooms - 1);
    openDoor(rx, ry, east);
  }
  // Furniture: boxes 0.5..2 m, kept 1.5 m off the room walls so doors stay usable.
  const int margin = static_cast<int>(1.5 / spec.resolution_m);
  const int lo_box = static_cast<int>(0.5 / spec.resolution_m), hi_box = static_cast<int>(2.0 / spec.resolution_m);
  for (int ry = 0; ry < rooms; ++ry)
    for (int rx = 0; rx < rooms; ++rx)
      for (int f = 0; f < spec.furniture_per_room; ++f) {
        const int w = lo_box + rng.below(hi_box - lo_box), h = lo_box + rng.below(hi_box - lo_box);
        const int span = pitch - 2 * margin;
        const int x = rx * pitch + margin + rng.below(std::max(1, span - w));
        const int y = ry * pitch + margin + rng.below(std::max(1, span - h));
        fillRect(g, x, y, x + w, y + h, occ);
      }
  return g;
}

}  // namespace slamnav::bench
