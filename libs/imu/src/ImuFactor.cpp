#include "slamnav/imu/ImuFactor.h"

#include "slamnav/imu/So3.h"

namespace slamnav::imu {

namespace {

NavState stateOf(const backend::Variable& pose, const backend::Variable& vel, const Eigen::Vector3d& lever) {
  NavState s;
  s.R_w_b = pose.q.toRotationMatrix();
  s.p_w_b = pose.t + s.R_w_b * lever;
  s.v_w_b = vel.vec.head<3>();
  return s;
}

ImuBias biasOf(const backend::Variable& b) { return {b.vec.head<3>(), b.vec.segment<3>(3)}; }

// Reorders state columns [phi p v] into the Se3 block (dt, dtheta) and the velocity block. With the
// lever arm p_imu = p + R Exp(phi) lever, so d p_imu / d phi = -R [lever]x adds to the phi columns.
void splitState(const Eigen::Matrix<double, 15, 9>& J, const Eigen::Matrix3d& R_w_b, const Eigen::Vector3d& lever,
                backend::JacobianBlock& pose, backend::JacobianBlock& vel) {
  pose.resize(15, 6);
  pose.leftCols<3>() = J.middleCols<3>(3);
  pose.rightCols<3>() = J.leftCols<3>() - J.middleCols<3>(3) * R_w_b * skew(lever);
  vel = J.rightCols<3>();
}

}  // namespace

ImuFactorEnds endsOf(const backend::VariableRefs& v, const Eigen::Vector3d& lever) {
  return {stateOf(*v[0], *v[1], lever), stateOf(*v[3], *v[4], lever), biasOf(*v[2]), biasOf(*v[5])};
}

ImuFactor::ImuFactor(const ImuFactorKeys& k, const PreintegratedImu& pre, const ImuNoiseParams& noise,
                     double gravity_mps2, const Eigen::Vector3d& lever_base_imu)
    : Factor({k.pose_i, k.vel_i, k.bias_i, k.pose_j, k.vel_j, k.bias_j}, imuInformation(pre, noise),
             backend::FactorRole::Imu),
      pre_(pre),
      gravity_mps2_(gravity_mps2),
      lever_(lever_base_imu) {}

backend::VariableKind ImuFactor::expectedKind(std::size_t i) const {
  return (i == 0 || i == 3) ? backend::VariableKind::Se3 : backend::VariableKind::Euclidean;
}

backend::Residual ImuFactor::residual(const backend::VariableRefs& vars) const {
  return imuResidual(endsOf(vars, lever_), pre_, gravity_mps2_);
}

void ImuFactor::linearize(const backend::VariableRefs& vars, backend::Linearization& out) const {
  const ImuFactorEnds ends = endsOf(vars, lever_);
  const ImuLinearization L = linearizeImuResidual(ends, pre_, gravity_mps2_);
  out.r = L.r;
  splitState(L.J_state_i, ends.state_i.R_w_b, lever_, out.J[0], out.J[1]);
  out.J[2] = L.J_bias_i;
  splitState(L.J_state_j, ends.state_j.R_w_b, lever_, out.J[3], out.J[4]);
  out.J[5] = L.J_bias_j;
}

}  // namespace slamnav::imu
