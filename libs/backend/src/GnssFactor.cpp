// GNSS antenna position with lever arm, 2D or 3D.
#include "slamnav/backend/GnssFactor.h"

#include "slamnav/backend/RelativePoseFactor.h"

namespace slamnav::backend {

GnssFactor::GnssFactor(Key k, VariableKind pose_kind, const Eigen::VectorXd& p_map_antenna,
                       const Eigen::VectorXd& p_base_antenna, const Eigen::MatrixXd& information)
    : Factor({k}, information, FactorRole::Gnss), kind_(pose_kind) {
  const int n = pose_kind == VariableKind::Se2 ? 2 : 3;
  measured_.head(n) = p_map_antenna.head(n);
  lever_.head(n) = p_base_antenna.head(n);
}

Residual GnssFactor::residual(const VariableRefs& v) const {
  Residual r;
  if (kind_ == VariableKind::Se2) {
    r = v[0]->se2.head<2>() + rot2(v[0]->se2.z()) * lever_.head<2>() - measured_.head<2>();
  } else {
    r = v[0]->t + v[0]->q * lever_ - measured_;
  }
  return r;
}

void GnssFactor::linearize(const VariableRefs& v, Linearization& out) const {
  out.r = residual(v);
  auto& J = out.J[0];
  if (kind_ == VariableKind::Se2) {
    const double c = std::cos(v[0]->se2.z()), s = std::sin(v[0]->se2.z());
    J.resize(2, 3);
    J << 1, 0, -s * lever_.x() - c * lever_.y(), 0, 1, c * lever_.x() - s * lever_.y();
  } else {
    J.resize(3, 6);
    J.leftCols<3>().setIdentity();
    J.rightCols<3>() = -v[0]->q.toRotationMatrix() * skew(lever_);
  }
}

}  // namespace slamnav::backend
