#include "slamnav/slam3d/EdgeInformation.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>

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

Eigen::Matrix<double, 6, 6> replaceDegenerateDirections(const Eigen::Matrix<double, 6, 6>& information,
                                                        const Eigen::Matrix<double, 6, 6>& basis, int dims,
                                                        double rms_radius_m, double sigma_m) {
  using M6 = Eigen::Matrix<double, 6, 6>;
  using V6 = Eigen::Matrix<double, 6, 1>;
  if (dims <= 0) return information;
  V6 s;  // tangent = s * scaled
  s << 1, 1, 1, Eigen::Vector3d::Constant(1.0 / std::max(rms_radius_m, 1e-3));
  const M6 Ls = s.asDiagonal() * information * s.asDiagonal();
  Eigen::Matrix<double, 6, Eigen::Dynamic> U = basis.leftCols(std::min(dims, 6));
  // Orthonormalise (the basis is eigenvectors already; keep it exact anyway).
  Eigen::HouseholderQR<Eigen::Matrix<double, 6, Eigen::Dynamic>> qr(U);
  U = qr.householderQ() * Eigen::Matrix<double, 6, Eigen::Dynamic>::Identity(6, U.cols());
  const M6 UUt = U * U.transpose();
  const M6 P = M6::Identity() - UUt;
  const M6 Ls2 = P * Ls * P + UUt / (sigma_m * sigma_m);
  const M6 out = s.cwiseInverse().asDiagonal() * Ls2 * s.cwiseInverse().asDiagonal();
  return 0.5 * (out + out.transpose());
}

Eigen::Matrix<double, 6, 6> informationInEdgeFrame(const Eigen::Matrix<double, 6, 6>& information_b,
                                                   const Eigen::Matrix3d& R_a_b) {
  // residual translation r_t = R_a_b rho_b, rotation r_r = phi_b: Lambda_r = J^-T Lambda_b J^-1, J = diag(R_a_b, I).
  Eigen::Matrix<double, 6, 6> J = Eigen::Matrix<double, 6, 6>::Identity();
  J.topLeftCorner<3, 3>() = R_a_b;
  return J * information_b * J.transpose();
}

}  // namespace slamnav::slam3d
