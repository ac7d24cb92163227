// Relative-pose residuals and their analytic Jacobians. Tangents: Se2 (δx, δy,
// δθ) global; Se3 translation global and rotation right-multiplied, R ← R·Exp(δθ).
#include "slamnav/backend/RelativePoseFactor.h"

#include "slamnav/common/Pose2.h"

namespace slamnav::backend {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

Eigen::Matrix3d quaternionRightJacobian(const Eigen::Quaterniond& q) {
  return q.w() * Eigen::Matrix3d::Identity() + skew(q.vec());
}

RelativePoseFactor2::RelativePoseFactor2(Key a, Key b, const Eigen::Vector3d& T_a_b,
                                         const Eigen::Matrix3d& information, FactorRole role)
    : Factor({a, b}, information, role), T_a_b_(T_a_b), omega_(information) {}

double RelativePoseFactor2::chi2(const VariableRefs& v) const {
  const Eigen::Vector3d& a = v[0]->se2;
  const Eigen::Vector3d& b = v[1]->se2;
  const double c = std::cos(a.z()), s = std::sin(a.z());
  const Eigen::Vector2d d = b.head<2>() - a.head<2>();
  const Eigen::Vector3d r(c * d.x() + s * d.y() - T_a_b_.x(), -s * d.x() + c * d.y() - T_a_b_.y(),
                          common::wrapAngle(b.z() - a.z() - T_a_b_.z()));
  return r.dot(omega_ * r);
}

Residual RelativePoseFactor2::residual(const VariableRefs& v) const {
  const Eigen::Vector3d& a = v[0]->se2;
  const Eigen::Vector3d& b = v[1]->se2;
  Residual r(3);
  r.head<2>() = rot2(a.z()).transpose() * (b.head<2>() - a.head<2>()) - T_a_b_.head<2>();
  r(2) = common::wrapAngle(b.z() - a.z() - T_a_b_.z());
  return r;
}

void RelativePoseFactor2::linearize(const VariableRefs& v, Linearization& out) const {
  const Eigen::Vector3d& a = v[0]->se2;
  const Eigen::Vector3d& b = v[1]->se2;
  const double c = std::cos(a.z()), s = std::sin(a.z());
  const Eigen::Vector2d d = b.head<2>() - a.head<2>();
  out.r.resize(3);
  out.r(0) = c * d.x() + s * d.y() - T_a_b_.x();
  out.r(1) = -s * d.x() + c * d.y() - T_a_b_.y();
  out.r(2) = common::wrapAngle(b.z() - a.z() - T_a_b_.z());
  auto& Ja = out.J[0];
  auto& Jb = out.J[1];
  Ja.resize(3, 3);
  Jb.resize(3, 3);
  Ja << -c, -s, -s * d.x() + c * d.y(),  //
      s, -c, -c * d.x() - s * d.y(),     //
      0, 0, -1;
  Jb << c, s, 0, -s, c, 0, 0, 0, 1;
}

RelativePoseFactor3::RelativePoseFactor3(Key a, Key b, const Eigen::Vector3d& t_a_b, const Eigen::Quaterniond& q_a_b,
                                         const Eigen::Matrix<double, 6, 6>& information, FactorRole role)
    : Factor({a, b}, information, role), t_a_b_(t_a_b), q_a_b_(q_a_b.normalized()) {}

Residual RelativePoseFactor3::residual(const VariableRefs& v) const {
  const Eigen::Quaterniond qa_inv = v[0]->q.conjugate();
  Residual r(6);
  r.head<3>() = qa_inv * (v[1]->t - v[0]->t) - t_a_b_;
  r.tail<3>() = 2.0 * (q_a_b_.conjugate() * (qa_inv * v[1]->q)).vec();
  return r;
}

void RelativePoseFactor3::linearize(const VariableRefs& v, Linearization& out) const {
  const Eigen::Matrix3d RaT = v[0]->q.conjugate().toRotationMatrix();
  const Eigen::Quaterniond q_ab_est = v[0]->q.conjugate() * v[1]->q;
  const Eigen::Quaterniond q_err = q_a_b_.conjugate() * q_ab_est;
  const Eigen::Vector3d p = RaT * (v[1]->t - v[0]->t);
  out.r.resize(6);
  out.r.head<3>() = p - t_a_b_;
  out.r.tail<3>() = 2.0 * q_err.vec();
  const Eigen::Matrix3d Qr = quaternionRightJacobian(q_err);
  auto& Ja = out.J[0];
  auto& Jb = out.J[1];
  Ja.setZero(6, 6);
  Jb.setZero(6, 6);
  Ja.topLeftCorner<3, 3>() = -RaT;
  Ja.topRightCorner<3, 3>() = skew(p);
  // q_err(δa) = q_err ⊗ Exp(−R_abᵀ δa)
  Ja.bottomRightCorner<3, 3>() = -Qr * q_ab_est.toRotationMatrix().transpose();
  Jb.topLeftCorner<3, 3>() = RaT;
  Jb.bottomRightCorner<3, 3>() = Qr;
}

}  // namespace slamnav::backend
