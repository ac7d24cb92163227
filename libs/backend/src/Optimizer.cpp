// Levenberg–Marquardt / Gauss–Newton driver. The damping follows Nielsen
// (1999) as Ceres' LevenbergMarquardtStrategy does: (H + λ·D)δ = −g with
// D = diag(H) clamped to [1e-6, 1e32]; on success λ ← λ·max(1/3, 1 − (2ρ−1)³),
// on failure λ ← λ·ν, ν ← 2ν.
#include "slamnav/backend/Optimizer.h"

#include <chrono>

#include "slamnav/backend/BlockOrdering.h"
#include "slamnav/backend/Gauge.h"
#include "slamnav/backend/NormalEquations.h"

namespace slamnav::backend {
namespace {

struct StepOutcome {
  bool solved = false;
  Eigen::VectorXd delta;
};

StepOutcome dampedStep(BlockHessian& system, LinearSolver& solver, double lambda, int& factorizations) {
  const Eigen::VectorXd diag = system.diagonal();
  if (lambda > 0) system.setDiagonal(diag + lambda * diag.cwiseMax(1e-6).cwiseMin(1e32));
  StepOutcome out;
  out.solved = solver.factorize(system.matrix());
  ++factorizations;
  if (out.solved) {
    out.delta = solver.solve(Eigen::VectorXd(-system.gradient()));
    out.solved = out.delta.allFinite();
  }
  system.setDiagonal(diag);
  return out;
}

int maxBlockDim(const PoseGraph& graph) {
  int d = 0;
  for (const auto& v : graph.variables()) d = std::max(d, v.dim());
  return d;
}

class Run {
 public:
  // H is laid out in a block-level fill-reducing order computed once, so the
  // solver's symbolic analysis runs once and no factorisation permutes H.
  Run(const PoseGraph& graph, const OptimizerParams& params, const std::vector<bool>& held)
      : Run(graph, params, held, fillReducingOrder(graph, held)) {}
  Run(const PoseGraph& graph, const OptimizerParams& params, const std::vector<bool>& held,
      const std::vector<int>& order)
      : graph_(graph), params_(params), system_(graph, held, order),
        solver_(makePreorderedLinearSolver(params.linear_solver, maxBlockDim(graph))) {
    solver_->analyze(system_.matrix());
  }

  /// Iterate from `values` (modified in place); returns the termination reason.
  /// `initial` / `cost` get the cost at the start and at the returned values.
  Termination iterate(std::vector<Variable>& values, int& iterations, Cost& initial, Cost& cost) {
    const bool lm = params_.algorithm == "levenberg_marquardt";
    double lambda = lm ? params_.initial_lambda : 0.0, nu = 2.0;
    cost = linearizeInto(graph_, values, system_);
    initial = cost;
    for (iterations = 0; iterations < params_.max_iterations;) {
      if (system_.gradient().lpNorm<Eigen::Infinity>() <= params_.gradient_tolerance) return Termination::SmallGradient;
      ++iterations;
      const StepOutcome step = dampedStep(system_, *solver_, lambda, factorizations_);
      if (!step.solved) {
        if (!lm || lambda > 1e16) return Termination::LinearSolverFailed;
        lambda *= nu;
        nu *= 2;
        continue;
      }
      const double x_norm = parameterNorm(values);
      if (step.delta.norm() <= params_.relative_step_tolerance * (x_norm + params_.relative_step_tolerance))
        return Termination::SmallStep;
      std::vector<Variable> candidate = applyStep(values, system_, step.delta);
      const Cost new_cost = evaluateCost(graph_, candidate);
      const double predicted = lambda * step.delta.dot(system_.diagonal().cwiseMax(1e-6).cwiseProduct(step.delta)) -
                               system_.gradient().dot(step.delta);
      const double rho = (cost.robust - new_cost.robust) / std::max(predicted, 1e-300);
      if (!lm && new_cost.robust > cost.robust) return Termination::NoImprovement;
      if (lm && !(rho > 1e-3)) {
        lambda *= nu;
        nu *= 2;
        continue;
      }
      const double relative = (cost.robust - new_cost.robust) / std::max(cost.robust, 1e-300);
      values = std::move(candidate);
      cost = new_cost;
      if (lm) {
        lambda *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3));
        nu = 2.0;
      }
      if (relative < params_.relative_decrease_tolerance) return Termination::RelativeDecrease;
      cost = linearizeInto(graph_, values, system_);
      // Close to the optimum (the last step gained little and the model matched, ρ ≈ 1)
      // the factorisation just made still describes H: one solve with it (a chord, i.e.
      // simplified Gauss–Newton, step) predicts the next decrease. When that is below the
      // tolerance the step is taken and checked like any other, instead of factorising H
      // again for a step that would gain just as little.
      if (relative < kChordGate && rho > 0.9 && iterations < params_.max_iterations) {
        const Termination t = chordStep(values, cost, iterations);
        if (t == Termination::RelativeDecrease) return t;
      }
    }
    return Termination::MaxIterations;
  }

  int factorizations() const { return factorizations_; }

  const char* solverName() const { return solver_->name(); }

 private:
  static constexpr double kChordGate = 0.05;
  int factorizations_ = 0;

  /// The chord step from `values` (system_ linearised there, solver_ holding the last
  /// factorisation). Taken when it lowers the cost; RelativeDecrease when that ends the run,
  /// MaxIterations (= keep iterating) otherwise.
  Termination chordStep(std::vector<Variable>& values, Cost& cost, int& iterations) {
    const Eigen::VectorXd g = system_.gradient();
    const Eigen::VectorXd delta = solver_->solve(Eigen::VectorXd(-g));
    if (!delta.allFinite()) return Termination::MaxIterations;
    const Eigen::VectorXd Hd = system_.matrix() * delta;  // H is stored with both triangles
    const double predicted = -g.dot(delta) - 0.5 * delta.dot(Hd);
    if (!(predicted > 0) || predicted >= params_.relative_decrease_tolerance * cost.robust)
      return Termination::MaxIterations;
    std::vector<Variable> candidate = applyStep(values, system_, delta);
    const Cost new_cost = evaluateCost(graph_, candidate);
    if (!(new_cost.robust <= cost.robust)) return Termination::MaxIterations;
    ++iterations;
    const double relative = (cost.robust - new_cost.robust) / std::max(cost.robust, 1e-300);
    values = std::move(candidate);
    cost = new_cost;
    if (relative < params_.relative_decrease_tolerance) return Termination::RelativeDecrease;
    cost = linearizeInto(graph_, values, system_);
    return Termination::MaxIterations;
  }

  const PoseGraph& graph_;
  const OptimizerParams& params_;
  BlockHessian system_;
  std::unique_ptr<LinearSolver> solver_;
};

}  // namespace

const char* terminationName(Termination t) {
  switch (t) {
    case Termination::RelativeDecrease: return "relative_decrease";
    case Termination::SmallStep: return "small_step";
    case Termination::SmallGradient: return "small_gradient";
    case Termination::MaxIterations: return "max_iterations";
    case Termination::NoImprovement: return "no_improvement";
    case Termination::LinearSolverFailed: return "linear_solver_failed";
    case Termination::NothingToOptimize: return "nothing_to_optimize";
  }
  return "?";
}

bool converged(Termination t) {
  return t == Termination::RelativeDecrease || t == Termination::SmallStep || t == Termination::SmallGradient ||
         t == Termination::NothingToOptimize;
}

OptimizeResult optimize(const PoseGraph& graph, const OptimizerParams& params) {
  return optimize(graph, graph.variables(), params);
}

OptimizeResult optimize(const PoseGraph& graph, const std::vector<Variable>& initial_values,
                        const OptimizerParams& params) {
  const auto t0 = std::chrono::steady_clock::now();
  if (initial_values.size() != graph.variables().size())
    throw GraphError("optimize: " + std::to_string(initial_values.size()) + " initial values for " +
                     std::to_string(graph.variables().size()) + " variables");
  OptimizeResult result;
  result.values = initial_values;
  const Gauge gauge = chooseGauge(graph);
  result.warnings = gauge.warnings;
  bool any_free = false;
  for (bool h : gauge.held) any_free = any_free || !h;
  Cost initial, final_cost;
  if (any_free && !graph.factors().empty()) {
    Run run(graph, params, gauge.held);
    result.termination = run.iterate(result.values, result.iterations, initial, final_cost);
    result.factorizations = run.factorizations();
    result.linear_solver = run.solverName();
  } else {
    initial = final_cost = evaluateCost(graph, result.values);
  }
  result.initial_chi2 = initial.chi2;
  result.initial_cost = initial.robust;
  result.final_chi2 = final_cost.chi2;
  result.final_cost = final_cost.robust;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace slamnav::backend
