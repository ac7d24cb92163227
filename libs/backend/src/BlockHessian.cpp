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
  // Factor variables and block-column neighbourhoods in flat arrays (one allocation each).
  const std::size_t nf = graph.factors().size();
  fstart_.assign(nf + 1, 0);
  bstart_.assign(nf + 1, 0);
  for (std::size_t f = 0; f < nf; ++f) {
    const std::size_t k = graph.factorVariables(f).size();
    fstart_[f + 1] = fstart_[f] + static_cast<int>(k);
    bstart_[f + 1] = bstart_[f] + static_cast<int>(k * k);
  }
  fvars_.resize(fstart_[nf]);
  std::vector<int> nb_start(nv + 1, 0);
  for (std::size_t f = 0; f < nf; ++f) {
    const auto& fv = graph.factorVariables(f);
    std::copy(fv.begin(), fv.end(), fvars_.begin() + fstart_[f]);
    for (int b : fv)
      if (offset_[b] >= 0) nb_start[b + 1] += static_cast<int>(fv.size());
  }
  for (int v = 0; v < nv; ++v) nb_start[v + 1] += nb_start[v] + (offset_[v] >= 0 ? 1 : 0);
  std::vector<int> nb(nb_start[nv]), fill(nb_start.begin(), nb_start.end() - 1);
  for (int v = 0; v < nv; ++v)
    if (offset_[v] >= 0) nb[fill[v]++] = v;
  for (std::size_t f = 0; f < nf; ++f)
    for (int i = fstart_[f]; i < fstart_[f + 1]; ++i)
      for (int j = fstart_[f]; j < fstart_[f + 1]; ++j)
        if (offset_[fvars_[i]] >= 0 && offset_[fvars_[j]] >= 0) nb[fill[fvars_[j]]++] = fvars_[i];
  // Sort each neighbourhood by offset, drop duplicates, compact in place.
  std::vector<int> nb_begin(nv + 1, 0);
  int out = 0;
  for (int v = 0; v < nv; ++v) {
    nb_begin[v] = out;
    auto first = nb.begin() + nb_start[v], last = nb.begin() + fill[v];
    std::sort(first, last, [&](int x, int y) { return offset_[x] < offset_[y]; });
    last = std::unique(first, last);
    for (auto it = first; it != last; ++it) nb[out++] = *it;
  }
  nb_begin[nv] = out;
  col_nnz_.assign(nv, 0);
  long nnz = 0;
  for (int v = 0; v < nv; ++v) {
    if (offset_[v] < 0) continue;
    for (int i = nb_begin[v]; i < nb_begin[v + 1]; ++i) col_nnz_[v] += dim_[nb[i]];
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
      for (int i = nb_begin[v]; i < nb_begin[v + 1]; ++i)
        for (int r = 0; r < dim_[nb[i]]; ++r) inner[pos++] = offset_[nb[i]] + r;
    }
  }
  outer[n_] = pos;
  auto blockIndex = [&](int a, int b) {
    if (offset_[a] < 0 || offset_[b] < 0) return -1;
    int row = 0;
    for (int i = nb_begin[b]; i < nb_begin[b + 1] && nb[i] != a; ++i) row += dim_[nb[i]];
    return col_start[b] + row;
  };
  fblock_.resize(bstart_[nf]);
  for (std::size_t f = 0; f < nf; ++f) {
    int* blk = fblock_.data() + bstart_[f];
    for (int i = fstart_[f]; i < fstart_[f + 1]; ++i)
      for (int j = fstart_[f]; j < fstart_[f + 1]; ++j) *blk++ = blockIndex(fvars_[i], fvars_[j]);
  }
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
void addFixed(const int* vars, int k, const int* blocks, const std::vector<int>& offset,
              const std::vector<int>& col_nnz, const Linearization& lin, const Information& omega_dyn, double w,
              double* values, Eigen::VectorXd& g) {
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
  const int* vars = fvars_.data() + fstart_[f];
  const int* blocks = fblock_.data() + bstart_[f];
  const int k = fstart_[f + 1] - fstart_[f];
  bool uniform = true;
  for (int i = 0; i < k; ++i) uniform = uniform && dim_[vars[i]] == omega.rows();
  if (uniform && omega.rows() == 3) return addFixed<3, 3>(vars, k, blocks, offset_, col_nnz_, lin, omega, w, H_.valuePtr(), g_);
  if (uniform && omega.rows() == 6) return addFixed<6, 6>(vars, k, blocks, offset_, col_nnz_, lin, omega, w, H_.valuePtr(), g_);
  const Residual wr = w * (omega * lin.r);
  double* values = H_.valuePtr();
  for (int b = 0; b < k; ++b) {
    const int vb = vars[b];
    if (offset_[vb] < 0) continue;
    const JacobianBlock W = w * (omega * lin.J[b]);
    g_.segment(offset_[vb], dim_[vb]).noalias() += lin.J[b].transpose() * wr;
    for (int a = 0; a < k; ++a) {
      const int idx = blocks[a * k + b];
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
