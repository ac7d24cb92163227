#include "slamnav/sim3d/Path.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace slamnav::sim3d {

namespace {
constexpr double kKnotStep_m = 0.5;

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : text) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}
}  // namespace

std::vector<PathPiece> parseSegments(const std::string& text, double transition_m) {
  std::vector<PathPiece> out;
  for (const auto& raw : split(text, ';')) {
    std::istringstream in(raw);
    std::string kind;
    if (!(in >> kind)) continue;  // empty item (e.g. trailing ';')
    std::vector<double> nums;
    double v;
    while (in >> v) nums.push_back(v);
    if (!in.eof()) throw std::invalid_argument("segment '" + raw + "': malformed number");
    if (kind == "straight") {
      if (nums.size() != 1 || nums[0] <= 0) throw std::invalid_argument("segment '" + raw + "': needs 'straight LENGTH_M' > 0");
      out.push_back({nums[0], 0, 0});
    } else if (kind == "left" || kind == "right") {
      if (nums.size() != 2 || nums[0] <= 0 || nums[1] <= 0)
        throw std::invalid_argument("segment '" + raw + "': needs '" + kind + " ANGLE_DEG RADIUS_M' > 0");
      const double sign = kind == "left" ? 1 : -1;
      const double angle = nums[0] * M_PI / 180, k = sign / nums[1];
      // Each transition turns transition_m * |k| / 2; the arc turns the rest.
      const double arc = (angle - transition_m / nums[1]) * nums[1];
      if (arc < 0)
        throw std::invalid_argument("segment '" + raw + "': turn too small for transition_length_m (needs ANGLE_DEG >= " +
                                    std::to_string(transition_m / nums[1] * 180 / M_PI) + ")");
      if (transition_m > 0) out.push_back({transition_m, 0, k});
      if (arc > 0) out.push_back({arc, k, k});
      if (transition_m > 0) out.push_back({transition_m, k, 0});
    } else {
      throw std::invalid_argument("segment '" + raw + "': unknown kind '" + kind + "' (straight, left, right)");
    }
  }
  if (out.empty()) throw std::invalid_argument("no segments");
  return out;
}

Path::Path(const std::vector<PathPiece>& pieces, const Eigen::Vector2d& start_xy_m, double start_heading_rad) {
  double s = 0, h = start_heading_rad;
  Eigen::Vector2d xy = start_xy_m;
  for (const auto& pp : pieces) {
    Piece p{s, pp.length_m, pp.k_start, pp.k_end, h};
    pieces_.push_back(p);
    const int n = std::max(1, int(std::ceil(pp.length_m / kKnotStep_m)));
    for (int i = 0; i < n; ++i) {
      const double u0 = pp.length_m * i / n, u1 = pp.length_m * (i + 1) / n;
      knot_s_.push_back(s + u0);
      knot_xy_.push_back(xy);
      xy += integrate(p, u0, u1);
    }
    s += pp.length_m;
    h = heading(p, pp.length_m);
  }
  length_ = s;
  knot_s_.push_back(s);
  knot_xy_.push_back(xy);
  pieces_.push_back({s, 1, 0, 0, h});  // sentinel: at the end the path continues straight
}

// Curvature blend b(x) = x - sin(2 pi x) / (2 pi), x = u / length: b' and b''
// vanish at both ends, so curvature, its rate and its second derivative are
// continuous (roll acceleration, and with it the IMU's lever-arm acceleration,
// has no jumps). Heading is its integral.
double Path::heading(const Piece& p, double u) {
  const double dk = p.kb - p.ka;
  if (dk == 0) return p.heading0 + p.ka * u;
  const double x = u / p.length, c = 2 * M_PI;
  return p.heading0 + p.ka * u + dk * p.length * (0.5 * x * x + (std::cos(c * x) - 1) / (c * c));
}

std::size_t Path::pieceAt(double s) const {
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), s, [](double v, const Piece& p) { return v < p.s0; });
  return it == pieces_.begin() ? 0 : std::size_t(it - pieces_.begin()) - 1;
}

Eigen::Vector2d Path::integrate(const Piece& p, double u0, double u1) const {
  // 5-point Gauss-Legendre: exact to ~1e-15 m over half a metre of transition.
  static const double x[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640, 0.9061798459386640};
  static const double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891,
                              0.2369268850561891};
  const double half = 0.5 * (u1 - u0), mid = 0.5 * (u0 + u1);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int i = 0; i < 5; ++i) {
    const double h = heading(p, mid + half * x[i]);
    sum += w[i] * Eigen::Vector2d(std::cos(h), std::sin(h));
  }
  return half * sum;
}

PathPoint Path::at(double s) const {
  s = std::clamp(s, 0.0, length_);
  const Piece& p = pieces_[pieceAt(s)];
  auto k = std::upper_bound(knot_s_.begin(), knot_s_.end(), s);
  const std::size_t ki = k == knot_s_.begin() ? 0 : std::size_t(k - knot_s_.begin()) - 1;
  // The knot lies in the same piece (every piece start is a knot).
  const double u_knot = knot_s_[ki] - p.s0, u = s - p.s0;
  PathPoint out;
  out.xy_m = knot_xy_[ki] + integrate(p, u_knot, u);
  out.heading_rad = heading(p, u);
  const double dk = p.kb - p.ka, x = u / p.length, c = 2 * M_PI;
  out.curvature_1pm = p.ka + dk * (x - std::sin(c * x) / c);
  out.curvature_rate_1pm2 = dk / p.length * (1 - std::cos(c * x));
  return out;
}

}  // namespace slamnav::sim3d
