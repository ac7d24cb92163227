// Ceres cost functors mirroring RelativePoseFactor2/3 (cf. ceres-solver
// examples/slam/pose_graph_{2,3}d), written here from the residual definition.
#include "CeresReference.h"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <chrono>

#include "slamnav/backend/Gauge.h"
#include "slamnav/backend/RelativePoseFactor.h"

namespace slamnav::bench {
namespace {

template <typename T>
T wrap(const T& a) {
  const T two_pi(2.0 * M_PI);
  return a - two_pi * ceres::floor((a + T(M_PI)) / two_pi);
}

struct Edge2Cost {
  Eigen::Vector3d m;
  Eigen::Matrix3d sqrt_info;
  template <typename T>
  bool operator()(const T* a, const T* b, T* res) const {
    const T c = ceres::cos(a[2]), s = ceres::sin(a[2]);
    const T dx = b[0] - a[0], dy = b[1] - a[1];
    Eigen::Matrix<T, 3, 1> e;
    e << c * dx + s * dy - T(m.x()), -s * dx + c * dy - T(m.y()), wrap(b[2] - a[2] - T(m.z()));
    Eigen::Map<Eigen::Matrix<T, 3, 1>> out(res);
    out = sqrt_info.cast<T>() * e;
    return true;
  }
};

struct Edge3Cost {
  Eigen::Vector3d t_ab;
  Eigen::Quaterniond q_ab;
  Eigen::Matrix<double, 6, 6> sqrt_info;
  template <typename T>
  bool operator()(const T* ta, const T* qa, const T* tb, const T* qb, T* res) const {
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> p_a(ta), p_b(tb);
    Eigen::Map<const Eigen::Quaternion<T>> q_a(qa), q_b(qb);
    const Eigen::Quaternion<T> q_a_inv = q_a.conjugate();
    const Eigen::Quaternion<T> q_ab_est = q_a_inv * q_b;
    const Eigen::Matrix<T, 3, 1> p_ab_est = q_a_inv * (p_b - p_a);
    const Eigen::Quaternion<T> dq = q_ab.template cast<T>().conjugate() * q_ab_est;
    Eigen::Matrix<T, 6, 1> e;
    e.template head<3>() = p_ab_est - t_ab.template cast<T>();
    e.template tail<3>() = T(2.0) * dq.vec();
    Eigen::Map<Eigen::Matrix<T, 6, 1>> out(res);
    out = sqrt_info.template cast<T>() * e;
    return true;
  }
};

template <int N>
Eigen::Matrix<double, N, N> sqrtInformation(const backend::Information& I) {
  return Eigen::Matrix<double, N, N>(I).llt().matrixU();  // UᵀU = Ω, so |U e|² = eᵀΩe
}

}  // namespace

ReferenceResult solveWithCeres(const backend::PoseGraph& graph, int max_iterations) {
  const auto t0 = std::chrono::steady_clock::now();
  ReferenceResult out;
  out.values = graph.variables();
  auto& v = out.values;
  std::vector<std::array<double, 4>> q(v.size());  // x y z w, Eigen's storage order
  for (std::size_t i = 0; i < v.size(); ++i) q[i] = {v[i].q.x(), v[i].q.y(), v[i].q.z(), v[i].q.w()};
  ceres::Problem problem;
  ceres::Manifold* quat = nullptr;
  for (std::size_t f = 0; f < graph.factors().size(); ++f) {
    const auto& fac = *graph.factors()[f].factor;
    const int a = graph.factorVariables(f)[0], b = graph.factorVariables(f)[1];
    if (const auto* e2 = dynamic_cast<const backend::RelativePoseFactor2*>(&fac)) {
      auto* cost = new ceres::AutoDiffCostFunction<Edge2Cost, 3, 3, 3>(
          new Edge2Cost{e2->measurement(), sqrtInformation<3>(fac.information())});
      problem.AddResidualBlock(cost, nullptr, v[a].se2.data(), v[b].se2.data());
    } else if (const auto* e3 = dynamic_cast<const backend::RelativePoseFactor3*>(&fac)) {
      auto* cost = new ceres::AutoDiffCostFunction<Edge3Cost, 6, 3, 4, 3, 4>(
          new Edge3Cost{e3->translation(), e3->rotation(), sqrtInformation<6>(fac.information())});
      problem.AddResidualBlock(cost, nullptr, v[a].t.data(), q[a].data(), v[b].t.data(), q[b].data());
      if (!quat) quat = new ceres::EigenQuaternionManifold;
      for (int i : {a, b}) problem.SetManifold(q[i].data(), quat);
    }
  }
  const backend::Gauge gauge = backend::chooseGauge(graph);
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!gauge.held[i]) continue;
    double* block = v[i].kind == backend::VariableKind::Se2 ? v[i].se2.data() : v[i].t.data();
    if (problem.HasParameterBlock(block)) problem.SetParameterBlockConstant(block);
    if (v[i].kind == backend::VariableKind::Se3 && problem.HasParameterBlock(q[i].data()))
      problem.SetParameterBlockConstant(q[i].data());
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  options.max_num_iterations = max_iterations;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i].kind == backend::VariableKind::Se3) v[i].q = Eigen::Quaterniond(q[i][3], q[i][0], q[i][1], q[i][2]).normalized();
    else v[i].se2.z() = std::atan2(std::sin(v[i].se2.z()), std::cos(v[i].se2.z()));
  out.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
  out.termination = ceres::TerminationTypeToString(summary.termination_type);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace slamnav::bench
