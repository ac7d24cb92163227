// The IMU preintegration factor for the back end: keys pose_i (Se3), vel_i
// (Euclidean 3), bias_i (Euclidean 6: gyro, accel), pose_j, vel_j, bias_j.
// Residual and Jacobians come from ImuResidual; this only maps variables
// (Se3 tangent order (dt, dtheta)) to and from it.
//
// Lever arm: the pose variables are the *base* frame; the IMU sits at
// lever_base_imu in it (samples already rotated into base axes). The
// preintegrated motion is the IMU point's, so the factor compares it with
// p_imu = p_base + R_w_base * lever and the velocity variables are the IMU
// point's velocity (v_imu = v_base + R_w_base (omega x lever)). Without it a
// 1.2 m high IMU reads the roll/pitch swing of the mast as translation.
#pragma once

#include "slamnav/backend/Factor.h"
#include "slamnav/imu/ImuResidual.h"

namespace slamnav::imu {

struct ImuFactorKeys {
  backend::Key pose_i, vel_i, bias_i, pose_j, vel_j, bias_j;
};

class ImuFactor : public backend::Factor {
 public:
  ImuFactor(const ImuFactorKeys& keys, const PreintegratedImu& pre, const ImuNoiseParams& noise,
            double gravity_mps2, const Eigen::Vector3d& lever_base_imu = Eigen::Vector3d::Zero());
  const char* typeName() const override { return "IMU"; }
  backend::VariableKind expectedKind(std::size_t key_index) const override;
  backend::Residual residual(const backend::VariableRefs& vars) const override;
  void linearize(const backend::VariableRefs& vars, backend::Linearization& out) const override;

 private:
  PreintegratedImu pre_;
  double gravity_mps2_;
  Eigen::Vector3d lever_;
};

/// The factor's ends read from its six variables (in key order); the positions are the IMU
/// point's (p_base + R lever).
ImuFactorEnds endsOf(const backend::VariableRefs& vars, const Eigen::Vector3d& lever_base_imu = Eigen::Vector3d::Zero());

}  // namespace slamnav::imu
