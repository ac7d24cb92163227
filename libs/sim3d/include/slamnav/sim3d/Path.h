// A car-like planar path from a list of segments ("straight 40; left 90 12;
// right 45 8"): straights and circular arcs joined by transition curves whose
// curvature, curvature rate and its derivative are continuous: yaw rate,
// lateral acceleration and the body roll that follows it stay smooth up to
// the roll acceleration (a linear clothoid would make the roll rate jump).
// Geometry as a function of arc length s.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace slamnav::sim3d {

struct PathPoint {
  Eigen::Vector2d xy_m = Eigen::Vector2d::Zero();
  double heading_rad = 0;
  double curvature_1pm = 0;       ///< dheading/ds
  double curvature_rate_1pm2 = 0; ///< dcurvature/ds
};

/// One piece: curvature from k_start to k_end over u in [0, length_m] along
/// kappa(u) = k_start + (k_end - k_start) b(u / length), b(x) = x - sin(2 pi x) / (2 pi).
struct PathPiece {
  double length_m = 0;
  double k_start = 0, k_end = 0;
};

/// Parses the segment list; throws std::invalid_argument with the offending
/// segment. Every turn "left|right ANGLE_DEG RADIUS_M" gets a clothoid entry
/// and exit of transition_m each (the turn angle includes them).
std::vector<PathPiece> parseSegments(const std::string& text, double transition_m);

class Path {
 public:
  Path(const std::vector<PathPiece>& pieces, const Eigen::Vector2d& start_xy_m, double start_heading_rad);

  double length() const { return length_; }
  /// Point at arc length s (clamped to [0, length]).
  PathPoint at(double s) const;

 private:
  struct Piece {
    double s0, length, ka, kb, heading0;
  };
  std::size_t pieceAt(double s) const;
  static double heading(const Piece& p, double u);
  Eigen::Vector2d integrate(const Piece& p, double u0, double u1) const;  ///< Gauss-Legendre, short intervals

  std::vector<Piece> pieces_;
  double length_ = 0;
  // Positions at knots no more than kKnotStep_m apart (and at every piece start).
  std::vector<double> knot_s_;
  std::vector<Eigen::Vector2d> knot_xy_;
};

}  // namespace slamnav::sim3d
