// The IMU preintegration factor for the back end: keys pose_i (Se3), vel_i
// (Euclidean 3), bias_i (Euclidean 6: gyro, accel), pose_j, vel_j, bias_j.
// Residual and Jacobians come from ImuResidual; this only maps variables
// (Se3 tangent order (dt, dtheta)) to and from it.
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
            double gravity_mps2);
  const char* typeName() const override { return "IMU"; }
  backend::VariableKind expectedKind(std::size_t key_index) const override;
  backend::Residual residual(const backend::VariableRefs& vars) const override;
  void linearize(const backend::VariableRefs& vars, backend::Linearization& out) const override;

 private:
  PreintegratedImu pre_;
  double gravity_mps2_;
};

/// The factor's ends read from its six variables (in key order).
ImuFactorEnds endsOf(const backend::VariableRefs& vars);

}  // namespace slamnav::imu
