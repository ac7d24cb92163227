#include "slamnav/odometry/CorrelativeMatcher.h"

#include <algorithm>
#include <climits>
#include <cmath>

#include "slamnav/odometry/IcpMatcher.h"

namespace slamnav::odometry {

namespace {
struct Candidate {
  int angle = 0, dx = 0, dy = 0;
  float score = 0.f;
};

// Cells of the source points for every yaw of the search.
struct RotatedScans {
  std::vector<double> yaw;
  std::vector<std::vector<Eigen::Vector2i>> cells;
  /// Per yaw: each cell's row-major index (y * width + x) and the cells'
  /// bounding box (min x, min y, max x, max y), for the all-inside fast path.
  std::vector<std::vector<long>> flat;
  std::vector<Eigen::Vector4i> box;
};

RotatedScans rotate(const Points2& src, const LikelihoodGrid& grid, const common::Pose2& guess,
                    const WideSearchParams& p) {
  // Step so that a point at the 90th-percentile range moves by about one cell.
  std::vector<double> r;
  for (const auto& q : src) r.push_back(q.norm());
  std::nth_element(r.begin(), r.begin() + long(r.size() * 9 / 10), r.end());
  const double reach = std::max(r[r.size() * 9 / 10], 1.0);
  const double step = std::acos(std::max(-1.0, 1.0 - p.resolution_m * p.resolution_m / (2 * reach * reach)));
  const double window = p.angular_window_deg * M_PI / 180.0;
  const int n = int(std::ceil(window / step));
  RotatedScans out;
  for (int k = -n; k <= n; ++k) {
    const common::Pose2 T(guess.x, guess.y, guess.yaw + k * step);
    std::vector<Eigen::Vector2i> c;
    c.reserve(src.size());
    const Eigen::Matrix2d R = T.rotation();
    const Eigen::Vector2d t = T.translation();
    for (const auto& q : src) c.push_back(grid.cellOf(R * q + t));
    std::vector<long> f;
    f.reserve(c.size());
    Eigen::Vector4i b(INT_MAX, INT_MAX, INT_MIN, INT_MIN);
    for (const auto& cell : c) {
      f.push_back(long(cell.y()) * long(grid.width()) + long(cell.x()));
      b = Eigen::Vector4i(std::min(b(0), cell.x()), std::min(b(1), cell.y()), std::max(b(2), cell.x()),
                          std::max(b(3), cell.y()));
    }
    out.yaw.push_back(guess.yaw + k * step);
    out.cells.push_back(std::move(c));
    out.flat.push_back(std::move(f));
    out.box.push_back(b);
  }
  return out;
}

float score(const LikelihoodGrid& g, const RotatedScans& scans, int angle, int h, int dx, int dy) {
  // Same sum, same order as summing g.at(h, ...) over the cells.
  const float* level = g.level(h);
  const auto& cells = scans.cells[std::size_t(angle)];
  const Eigen::Vector4i& b = scans.box[std::size_t(angle)];
  float s = 0.f;
  if (b(0) + dx >= 0 && b(1) + dy >= 0 && b(2) + dx < g.width() && b(3) + dy < g.height()) {
    // Every cell inside: no per-cell bounds test, same terms in the same order.
    const long offset = long(dy) * long(g.width()) + long(dx);
    for (const long f : scans.flat[std::size_t(angle)]) s += level[f + offset];
    return s / float(cells.size());
  }
  const unsigned W = unsigned(g.width()), H = unsigned(g.height());
  for (const auto& c : cells) {
    const unsigned ix = unsigned(c.x() + dx), iy = unsigned(c.y() + dy);
    s += (ix < W && iy < H) ? level[std::size_t(iy) * W + ix] : 0.f;
  }
  return s / float(cells.size());
}

// score() of up to four offsets at once: the same sums in the same order,
// accumulated side by side (four independent dependency chains instead of one).
void score4(const LikelihoodGrid& g, const RotatedScans& scans, int angle, int h, const int* dx, const int* dy, int n,
            float* out) {
  const Eigen::Vector4i& b = scans.box[std::size_t(angle)];
  long off[4];
  int inside = 0;
  for (int i = 0; i < n; ++i) {
    if (b(0) + dx[i] >= 0 && b(1) + dy[i] >= 0 && b(2) + dx[i] < g.width() && b(3) + dy[i] < g.height()) {
      off[i] = long(dy[i]) * long(g.width()) + long(dx[i]);
      ++inside;
    } else {
      off[i] = -1;
    }
  }
  if (inside < n || n < 2) {
    for (int i = 0; i < n; ++i) out[i] = score(g, scans, angle, h, dx[i], dy[i]);
    return;
  }
  for (int i = n; i < 4; ++i) off[i] = off[0];  // padding lanes, discarded
  const float* level = g.level(h);
  const float* l0 = level + off[0];
  const float* l1 = level + off[1];
  const float* l2 = level + off[2];
  const float* l3 = level + off[3];
  float s0 = 0.f, s1 = 0.f, s2 = 0.f, s3 = 0.f;
  for (const long f : scans.flat[std::size_t(angle)]) {
    s0 += l0[f];
    s1 += l1[f];
    s2 += l2[f];
    s3 += l3[f];
  }
  const float m = float(scans.cells[std::size_t(angle)].size());
  const float sums[4] = {s0, s1, s2, s3};
  for (int i = 0; i < n; ++i) out[i] = sums[i] / m;
}

struct Search {
  const LikelihoodGrid& grid;
  const RotatedScans& scans;
  int window;
  Candidate best;
  std::size_t nodes = 0;

  // Depth-first, best child first; prune whatever cannot beat the best leaf.
  // (std::sort over the same sequence as before: same order among ties.)
  void branch(Candidate* cands, std::size_t n, int h) {
    std::sort(cands, cands + n, [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
    for (std::size_t i = 0; i < n; ++i) {
      const Candidate& c = cands[i];
      if (c.score <= best.score) return;
      if (h == 0) {
        best = c;
        continue;
      }
      const int s = 1 << (h - 1);
      Candidate kids[4];
      int kdx[4], kdy[4];
      int nk = 0;
      for (int oy : {0, s})
        for (int ox : {0, s}) {
          const int dx = c.dx + ox, dy = c.dy + oy;
          if (dx > window || dy > window) continue;
          kdx[nk] = dx, kdy[nk] = dy, ++nk;
        }
      float sc[4];
      score4(grid, scans, c.angle, h - 1, kdx, kdy, nk, sc);
      for (int k = 0; k < nk; ++k) kids[k] = {c.angle, kdx[k], kdy[k], sc[k]};
      nodes += std::size_t(nk);
      branch(kids, std::size_t(nk), h - 1);
    }
  }
};
}  // namespace

CorrelativeMatcher::CorrelativeMatcher(const WideSearchParams& params, const MatcherParams& refine)
    : params_(params), refine_(refine) {}

LikelihoodGrid CorrelativeMatcher::gridFor(const Points2& target_points) const {
  const double margin = params_.linear_window_m + 3 * params_.sigma_m;
  return LikelihoodGrid(target_points, params_.resolution_m, params_.sigma_m, margin, params_.levels);
}

WideSearchResult CorrelativeMatcher::search(const Points2& source, const LikelihoodGrid& grid,
                                            const common::Pose2& guess, double linear_window_m) const {
  WideSearchResult out;
  out.T_target_source = guess;
  if (source.empty()) return out;
  const RotatedScans scans = rotate(source, grid, guess, params_);
  const double window_m = linear_window_m > 0 ? linear_window_m : params_.linear_window_m;
  const int w = int(std::ceil(window_m / grid.resolution()));
  const int top = grid.levels() - 1, step = 1 << top;
  Search s{grid, scans, w, Candidate{0, 0, 0, float(params_.min_score)}};
  std::vector<Candidate> roots;
  for (int a = 0; a < int(scans.yaw.size()); ++a)
    for (int dy = -w; dy <= w; dy += step)
      for (int dx0 = -w; dx0 <= w; dx0 += 4 * step) {
        int dxs[4], dys[4], n = 0;
        for (int dx = dx0; dx <= w && n < 4; dx += step) dxs[n] = dx, dys[n] = dy, ++n;
        float sc[4];
        score4(grid, scans, a, top, dxs, dys, n, sc);
        for (int i = 0; i < n; ++i) roots.push_back({a, dxs[i], dy, sc[i]});
      }
  s.nodes = roots.size();
  s.branch(roots.data(), roots.size(), top);
  out.nodes = s.nodes;
  out.found = s.best.score > params_.min_score;
  if (!out.found) return out;
  out.score = s.best.score;
  out.T_target_source = common::Pose2(guess.x + s.best.dx * grid.resolution(), guess.y + s.best.dy * grid.resolution(),
                                      scans.yaw[std::size_t(s.best.angle)]);
  return out;
}

WideMatchResult CorrelativeMatcher::match(const Points2& source, const MatchTarget& target,
                                          const common::Pose2& guess) const {
  WideMatchResult out;
  out.search = search(source, gridFor(target.points()), guess);
  if (!out.search.found) {
    out.match.T_target_source = guess;
    out.match.status = source.empty() || target.empty() ? MatchStatus::TooFewPoints : MatchStatus::NoCandidate;
    return out;
  }
  const IcpMatcher icp(refine_, /*point_to_line=*/true);
  out.match = icp.match(source, target, out.search.T_target_source, params_.refine_correspondence_m);
  return out;
}

}  // namespace slamnav::odometry
