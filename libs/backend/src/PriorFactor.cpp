// Absolute pose priors: residual and identity-like Jacobians.
#include "slamnav/backend/PriorFactor.h"

#include "slamnav/backend/RelativePoseFactor.h"
#include "slamnav/common/Pose2.h"

namespace slamnav::backend {

PriorFactor2::PriorFactor2(Key k, const Eigen::Vector3d& T_map_base, const Eigen::Matrix3d& information)
    : Factor({k}, information, FactorRole::Prior), prior_(T_map_base) {}

Residual PriorFactor2::residual(const VariableRefs& v) const {
  Residual r(3);
  r.head<2>() = v[0]->se2.head<2>() - prior_.head<2>();
  r(2) = common::wrapAngle(v[0]->se2.z() - prior_.z());
  return r;
}

void PriorFactor2::linearize(const VariableRefs& v, Linearization& out) const {
  out.r = residual(v);
  out.J[0].setIdentity(3, 3);
}

PriorFactor3::PriorFactor3(Key k, const Eigen::Vector3d& t, const Eigen::Quaterniond& q,
                           const Eigen::Matrix<double, 6, 6>& information)
    : Factor({k}, information, FactorRole::Prior), t_(t), q_(q.normalized()) {}

Residual PriorFactor3::residual(const VariableRefs& v) const {
  Residual r(6);
  r.head<3>() = v[0]->t - t_;
  r.tail<3>() = 2.0 * (q_.conjugate() * v[0]->q).vec();
  return r;
}

void PriorFactor3::linearize(const VariableRefs& v, Linearization& out) const {
  const Eigen::Quaterniond q_err = q_.conjugate() * v[0]->q;
  out.r.resize(6);
  out.r.head<3>() = v[0]->t - t_;
  out.r.tail<3>() = 2.0 * q_err.vec();
  out.J[0].setIdentity(6, 6);
  out.J[0].bottomRightCorner<3, 3>() = quaternionRightJacobian(q_err);
}

}  // namespace slamnav::backend
