#include "slamnav/imu/ImuFactor.h"

namespace slamnav::imu {

namespace {

NavState stateOf(const backend::Variable& pose, const backend::Variable& vel) {
  NavState s;
  s.R_w_b = pose.q.toRotationMatrix();
  s.p_w_b = pose.t;
  s.v_w_b = vel.vec.head<3>();
  return s;
}

ImuBias biasOf(const backend::Variable& b) { return {b.vec.head<3>(), b.vec.segment<3>(3)}; }

// Reorders state columns [phi p v] into the Se3 block (dt, dtheta) and the velocity block.
void splitState(const Eigen::Matrix<double, 15, 9>& J, backend::JacobianBlock& pose, backend::JacobianBlock& vel) {
  pose.resize(15, 6);
  pose.leftCols<3>() = J.middleCols<3>(3);
  pose.rightCols<3>() = J.leftCols<3>();
  vel = J.rightCols<3>();
}

}  // namespace

ImuFactorEnds endsOf(const backend::VariableRefs& v) {
  return {stateOf(*v[0], *v[1]), stateOf(*v[3], *v[4]), biasOf(*v[2]), biasOf(*v[5])};
}

ImuFactor::ImuFactor(const ImuFactorKeys& k, const PreintegratedImu& pre, const ImuNoiseParams& noise,
                     double gravity_mps2)
    : Factor({k.pose_i, k.vel_i, k.bias_i, k.pose_j, k.vel_j, k.bias_j}, imuInformation(pre, noise),
             backend::FactorRole::Imu),
      pre_(pre),
      gravity_mps2_(gravity_mps2) {}

backend::VariableKind ImuFactor::expectedKind(std::size_t i) const {
  return (i == 0 || i == 3) ? backend::VariableKind::Se3 : backend::VariableKind::Euclidean;
}

backend::Residual ImuFactor::residual(const backend::VariableRefs& vars) const {
  return imuResidual(endsOf(vars), pre_, gravity_mps2_);
}

void ImuFactor::linearize(const backend::VariableRefs& vars, backend::Linearization& out) const {
  const ImuLinearization L = linearizeImuResidual(endsOf(vars), pre_, gravity_mps2_);
  out.r = L.r;
  splitState(L.J_state_i, out.J[0], out.J[1]);
  out.J[2] = L.J_bias_i;
  splitState(L.J_state_j, out.J[3], out.J[4]);
  out.J[5] = L.J_bias_j;
}

}  // namespace slamnav::imu
