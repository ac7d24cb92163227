// Variable construction and on-manifold retraction.
#include "slamnav/backend/Variable.h"

#include <cmath>

#include "slamnav/common/Pose2.h"

namespace slamnav::backend {

Variable Variable::makeSe2(Key k, double x, double y, double yaw, bool fixed) {
  Variable v;
  v.key = k;
  v.kind = VariableKind::Se2;
  v.se2 = {x, y, common::wrapAngle(yaw)};
  v.fixed = fixed;
  return v;
}

Variable Variable::makeSe3(Key k, const Eigen::Vector3d& t, const Eigen::Quaterniond& q, bool fixed) {
  Variable v;
  v.key = k;
  v.kind = VariableKind::Se3;
  v.t = t;
  v.q = q.normalized();
  v.fixed = fixed;
  return v;
}

Variable Variable::makeEuclidean(Key k, const Eigen::VectorXd& value, bool fixed) {
  Variable v;
  v.key = k;
  v.kind = VariableKind::Euclidean;
  v.vec = value;
  v.fixed = fixed;
  return v;
}

int Variable::dim() const {
  switch (kind) {
    case VariableKind::Se2: return 3;
    case VariableKind::Se3: return 6;
    case VariableKind::Euclidean: return static_cast<int>(vec.size());
  }
  return 0;
}

void Variable::retract(const double* d) {
  switch (kind) {
    case VariableKind::Se2:
      se2.x() += d[0];
      se2.y() += d[1];
      se2.z() = common::wrapAngle(se2.z() + d[2]);
      break;
    case VariableKind::Se3:
      t += Eigen::Vector3d(d[0], d[1], d[2]);
      q = (q * expSo3(Eigen::Vector3d(d[3], d[4], d[5]))).normalized();
      break;
    case VariableKind::Euclidean:
      vec += Eigen::Map<const Eigen::VectorXd>(d, vec.size());
      break;
  }
}

double Variable::distance(const Variable& o) const {
  switch (kind) {
    case VariableKind::Se2:
      return std::max({std::abs(se2.x() - o.se2.x()), std::abs(se2.y() - o.se2.y()),
                       std::abs(common::wrapAngle(se2.z() - o.se2.z()))});
    case VariableKind::Se3:
      return std::max((t - o.t).cwiseAbs().maxCoeff(), o.q.angularDistance(q));
    case VariableKind::Euclidean:
      return (vec - o.vec).cwiseAbs().maxCoeff();
  }
  return 0;
}

Eigen::Matrix3d Variable::rotation3() const {
  if (kind == VariableKind::Se3) return q.toRotationMatrix();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  R.topLeftCorner<2, 2>() = rot2(se2.z());
  return R;
}

Eigen::Matrix2d rot2(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  return R;
}

Eigen::Quaterniond expSo3(const Eigen::Vector3d& w) {
  const double theta2 = w.squaredNorm();
  if (theta2 < 1e-20) return Eigen::Quaterniond(1.0, 0.5 * w.x(), 0.5 * w.y(), 0.5 * w.z()).normalized();
  const double theta = std::sqrt(theta2);
  const double s = std::sin(0.5 * theta) / theta;
  return Eigen::Quaterniond(std::cos(0.5 * theta), s * w.x(), s * w.y(), s * w.z());
}

}  // namespace slamnav::backend
