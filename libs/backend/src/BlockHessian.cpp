// Pattern construction and in-place block accumulation of the normal equations.
#include "slamnav/backend/BlockHessian.h"

#include <algorithm>
#include <cassert>

namespace slamnav::backend {

namespace {

std::vector<int> freeInIndexOrder(const std::vector<bool>& held) {
  std::vector<int> order;
  for (std::size_t v = 0; v < held.size(); ++v)
    if (!held[v]) order.push_back(static_cast<int>(v));
  return order;
}

}  // namespace

BlockHessian::BlockHessian(const PoseGraph& graph, const std::vector<bool>& held)
    : BlockHessian(graph, held, freeInIndexOrder(held)) {}

BlockHessian::BlockHessian(const PoseGraph& graph, const std::vector<bool>& held, const std::vector<int>& order) {
  const auto& vars = graph.variables();
  const int nv = static_cast<int>(vars.size());
  offset_.assign(nv, -1);
  dim_.resize(nv);
  for (int v = 0; v < nv; ++v) dim_[v] = vars[v].dim();
  (void)held;  // only checked below
  for (int v : order) {
    assert(!held[v] && offset_[v] < 0);
    offset_[v] = n_;
    n_ += dim_[v];
  }
  // Block-column neighbourhoods, sorted by offset.
  std::vector<std::vector<int>> nb(nv);
  for (std::size_t f = 0; f < graph.factors().size(); ++f) {
    vars_.push_back(graph.factorVariables(f));
    for (int a : vars_.back())
      for (int b : vars_.back())
        if (offset_[a] >= 0 && offset_[b] >= 0) nb[b].push_back(a);
  }
  for (int v = 0; v < nv; ++v) {
    if (offset_[v] >= 0) nb[v].push_back(v);
    std::sort(nb[v].begin(), nb[v].end(), [&](int a, int b) { return offset_[a] < offset_[b]; });
    nb[v].erase(std::unique(nb[v].begin(), nb[v].end()), nb[v].end());
  }
  col_nnz_.assign(nv, 0);
  long nnz = 0;
  for (int v = 0; v < nv; ++v) {
    if (offset_[v] < 0) continue;
    for (int a : nb[v]) col_nnz_[v] += dim_[a];
    nnz += static_cast<long>(col_nnz_[v]) * dim_[v];
  }
  H_.resize(n_, n_);
  H_.resizeNonZeros(nnz);
  int* outer = H_.outerIndexPtr();
  int* inner = H_.innerIndexPtr();
  std::vector<int> col_start(nv, -1);  // value index of the first entry of v's first column
  int pos = 0;
  for (int v : order) {
    col_start[v] = pos;
    for (int c = 0; c < dim_[v]; ++c) {
      outer[offset_[v] + c] = pos;
      for (int a : nb[v])
        for (int r = 0; r < dim_[a]; ++r) inner[pos++] = offset_[a] + r;
    }
  }
  outer[n_] = pos;
  auto blockIndex = [&](int a, int b) {
    if (offset_[a] < 0 || offset_[b] < 0) return -1;
    int row = 0;
    for (int x : nb[b]) {
      if (x == a) break;
      row += dim_[x];
    }
    return col_start[b] + row;
  };
  block_.resize(vars_.size());
  for (std::size_t f = 0; f < vars_.size(); ++f)
    for (int a : vars_[f])
      for (int b : vars_[f]) block_[f].push_back(blockIndex(a, b));
  diag_index_.resize(n_);
  for (int v = 0; v < nv; ++v) {
    if (offset_[v] < 0) continue;
    const int start = blockIndex(v, v);
    for (int c = 0; c < dim_[v]; ++c) diag_index_[offset_[v] + c] = start + c * col_nnz_[v] + c;
  }
  g_.setZero(n_);
  setZero();
}

void BlockHessian::setZero() {
  std::fill(H_.valuePtr(), H_.valuePtr() + H_.nonZeros(), 0.0);
  g_.setZero();
}

namespace {

using Stride = Eigen::OuterStride<>;

/// Fixed-size path for factors of dimension R on variables of dimension C
/// (SE(2): 3×3, SE(3): 6×6), where dynamic-size products would dominate.
template <int R, int C>
void addFixed(const std::vector<int>& vars, const std::vector<int>& blocks, const std::vector<int>& offset,
              const std::vector<int>& col_nnz, const Linearization& lin, const Information& omega_dyn, double w,
              double* values, Eigen::VectorXd& g) {
  const int k = static_cast<int>(vars.size());
  const Eigen::Matrix<double, R, R> omega = w * omega_dyn;
  const Eigen::Matrix<double, R, 1> wr = omega * lin.r;
  Eigen::Matrix<double, R, C> J[kMaxFactorKeys], W[kMaxFactorKeys];
  for (int b = 0; b < k; ++b) {
    J[b] = lin.J[b];
    W[b].noalias() = omega * J[b];
  }
  for (int b = 0; b < k; ++b) {
    if (offset[vars[b]] < 0) continue;
    g.segment<C>(offset[vars[b]]).noalias() += J[b].transpose() * wr;
    for (int a = 0; a < k; ++a) {
      const int idx = blocks[a * k + b];
      if (idx < 0) continue;
      Eigen::Map<Eigen::Matrix<double, C, C>, 0, Stride> blk(values + idx, Stride(col_nnz[vars[b]]));
      blk.noalias() += J[a].transpose() * W[b];
    }
  }
}

}  // namespace

void BlockHessian::add(std::size_t f, const Linearization& lin, const Information& omega, double w) {
  const auto& vars = vars_[f];
  const int k = static_cast<int>(vars.size());
  bool uniform = true;
  for (int v : vars) uniform = uniform && dim_[v] == omega.rows();
  if (uniform && omega.rows() == 3) return addFixed<3, 3>(vars, block_[f], offset_, col_nnz_, lin, omega, w, H_.valuePtr(), g_);
  if (uniform && omega.rows() == 6) return addFixed<6, 6>(vars, block_[f], offset_, col_nnz_, lin, omega, w, H_.valuePtr(), g_);
  const Residual wr = w * (omega * lin.r);
  double* values = H_.valuePtr();
  for (int b = 0; b < k; ++b) {
    const int vb = vars[b];
    if (offset_[vb] < 0) continue;
    const JacobianBlock W = w * (omega * lin.J[b]);
    g_.segment(offset_[vb], dim_[vb]).noalias() += lin.J[b].transpose() * wr;
    for (int a = 0; a < k; ++a) {
      const int idx = block_[f][a * k + b];
      if (idx < 0) continue;
      Eigen::Map<Eigen::MatrixXd, 0, Stride> blk(values + idx, dim_[vars[a]], dim_[vb], Stride(col_nnz_[vb]));
      blk.noalias() += lin.J[a].transpose() * W;
    }
  }
}

Eigen::VectorXd BlockHessian::diagonal() const {
  Eigen::VectorXd d(n_);
  for (int i = 0; i < n_; ++i) d[i] = H_.valuePtr()[diag_index_[i]];
  return d;
}

void BlockHessian::setDiagonal(const Eigen::VectorXd& d) {
  for (int i = 0; i < n_; ++i) H_.valuePtr()[diag_index_[i]] = d[i];
}

}  // namespace slamnav::backend
