// Small dense kernels shared by the two elimination modes of IncrementalCholesky
// (fixed-size paths for 3- and 6-blocks).
#pragma once

#include <Eigen/Core>

namespace slamnav::backend::cholesky_kernels {

using Stride = Eigen::OuterStride<>;
using MapM = Eigen::Map<Eigen::MatrixXd, 0, Stride>;
using CMapM = Eigen::Map<const Eigen::MatrixXd, 0, Stride>;

using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 15, 1>;

/// acc (ri × cj, leading dimension ri) −= A (ri × k, ld_a) · Bᵀ (B: cj × k, ld_b); fixed sizes for 3- and 6-blocks.
inline void subtractOuter(double* acc, const double* A, int lda, const double* B, int ldb, int ri, int cj, int k) {
  if (ri == 3 && cj == 3 && k == 3) {
    Eigen::Map<Eigen::Matrix3d>(acc).noalias() -=
        Eigen::Map<const Eigen::Matrix3d, 0, Stride>(A, Stride(lda)) *
        Eigen::Map<const Eigen::Matrix3d, 0, Stride>(B, Stride(ldb)).transpose();
  } else if (ri == 6 && cj == 6 && k == 6) {
    using M6 = Eigen::Matrix<double, 6, 6>;
    Eigen::Map<M6>(acc).noalias() -=
        Eigen::Map<const M6, 0, Stride>(A, Stride(lda)) * Eigen::Map<const M6, 0, Stride>(B, Stride(ldb)).transpose();
  } else {
    MapM(acc, ri, cj, Stride(ri)).noalias() -= CMapM(A, ri, k, Stride(lda)) * CMapM(B, cj, k, Stride(ldb)).transpose();
  }
}

/// out (r) −= A (r × c, ld) · x, or with `transpose` out (c) −= Aᵀ x.
inline void subtractProduct(Vec& out, const double* A, int ld, int r, int c, const Eigen::VectorXd& x, bool transpose) {
  if (r == 3 && c == 3) {
    const Eigen::Map<const Eigen::Matrix3d, 0, Stride> M(A, Stride(ld));
    if (transpose) out.noalias() -= M.transpose() * Eigen::Map<const Eigen::Vector3d>(x.data());
    else out.noalias() -= M * Eigen::Map<const Eigen::Vector3d>(x.data());
  } else if (r == 6 && c == 6) {
    const Eigen::Map<const Eigen::Matrix<double, 6, 6>, 0, Stride> M(A, Stride(ld));
    using V6 = Eigen::Matrix<double, 6, 1>;
    if (transpose) out.noalias() -= M.transpose() * Eigen::Map<const V6>(x.data());
    else out.noalias() -= M * Eigen::Map<const V6>(x.data());
  } else {
    const CMapM M(A, r, c, Stride(ld));
    if (transpose) out.noalias() -= M.transpose() * x;
    else out.noalias() -= M * x;
  }
}


}  // namespace slamnav::backend::cholesky_kernels
