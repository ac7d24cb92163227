// One optimisation variable: an SE(2) pose (x, y, yaw), an SE(3) pose (unit
// quaternion + translation) or a Euclidean vector (velocities, IMU biases).
// Updates are on-manifold: SE(3) rotations are retracted through the
// exponential map and renormalised, so they stay orthonormal (seed 000 §4.4).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "slamnav/backend/Key.h"

namespace slamnav::backend {

enum class VariableKind { Se2, Se3, Euclidean };

/// Largest tangent dimension of a variable (IMU bias / preintegration states).
constexpr int kMaxVariableDim = 15;

struct Variable {
  Key key;
  VariableKind kind = VariableKind::Se2;
  Eigen::Vector3d se2 = Eigen::Vector3d::Zero();           ///< (x, y, yaw) for Se2
  Eigen::Vector3d t = Eigen::Vector3d::Zero();             ///< translation for Se3
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();   ///< rotation for Se3
  Eigen::VectorXd vec;                                     ///< value for Euclidean
  bool fixed = false;  ///< held constant (gauge, FIX lines, known anchors)

  static Variable makeSe2(Key k, double x, double y, double yaw, bool fixed = false);
  static Variable makeSe3(Key k, const Eigen::Vector3d& t, const Eigen::Quaterniond& q, bool fixed = false);
  static Variable makeEuclidean(Key k, const Eigen::VectorXd& v, bool fixed = false);

  int dim() const;
  /// x ⊞ delta. Se2: (x, y) += delta.head(2), yaw wrapped; Se3: t += δt,
  /// q ← q ⊗ Exp(δθ) with tangent order (δt, δθ); Euclidean: v += δ.
  void retract(const double* delta);
  /// Largest |component| of the tangent difference (this ⊟ other), a cheap "moved by" measure.
  double distance(const Variable& other) const;
  Eigen::Matrix3d rotation3() const;  ///< rotation as a 3x3 (Se2 embedded in the plane)
};

/// Rotation matrix of a planar angle.
Eigen::Matrix2d rot2(double yaw);
/// Exp map of so(3) (Rodrigues), valid for any angle.
Eigen::Quaterniond expSo3(const Eigen::Vector3d& w);

}  // namespace slamnav::backend
