#include "slamnav/slam3d/EdgeInformation.h"

#include <Eigen/Eigenvalues>

namespace slamnav::slam3d {

Eigen::Matrix<double, 6, 6> edgeInformation(const Eigen::Matrix<double, 6, 6>& hessian, double scale,
                                            double sigma_translation_m, double sigma_rotation_rad,
                                            double min_information) {
  using M6 = Eigen::Matrix<double, 6, 6>;
  using V6 = Eigen::Matrix<double, 6, 1>;
  V6 floor_var;
  floor_var.head<3>().setConstant(sigma_translation_m * sigma_translation_m);
  floor_var.tail<3>().setConstant(sigma_rotation_rad * sigma_rotation_rad);
  M6 cov = floor_var.asDiagonal();
  const M6 S = 0.5 * (hessian + hessian.transpose()) * scale;
  Eigen::SelfAdjointEigenSolver<M6> es;
  if (S.allFinite()) es.compute(S);
  if (!S.allFinite() || es.info() != Eigen::Success) {
    cov += M6::Identity() / min_information;  // no usable Hessian: only the floor and the weakest prior
  } else {
    const V6 ev = es.eigenvalues().cwiseMax(min_information);
    cov += es.eigenvectors() * ev.cwiseInverse().asDiagonal() * es.eigenvectors().transpose();
  }
  const M6 cs = 0.5 * (cov + cov.transpose());
  Eigen::SelfAdjointEigenSolver<M6> ec(cs);
  const V6 ic = ec.eigenvalues().cwiseMax(1e-300).cwiseInverse();
  return ec.eigenvectors() * ic.asDiagonal() * ec.eigenvectors().transpose();
}

}  // namespace slamnav::slam3d
