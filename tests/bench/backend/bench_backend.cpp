// Pose-graph benchmark: on each shared g2o file, in one run and single-threaded,
// our optimiser (default ini/optimize.ini settings), Ceres 2.1 (same residuals,
// LM + SPARSE_NORMAL_CHOLESKY from the file's guess, and from our chordal guess),
// and MRPT's levmarq (2D, time-capped); then M3500 replayed edge by edge through
// the incremental optimiser. Writes the <!-- backend --> section of docs/benchmarks.md.
//
//   build-backend/bin/bench_backend [--mrpt-cap-s 120] [--out docs/benchmarks.md] [FILES...]
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "CeresReference.h"
#include "MrptReference.h"
#include "slamnav/backend/GraphFileIo.h"
#include "slamnav/backend/IncrementalOptimizer.h"
#include "slamnav/backend/Initialization.h"
#include "slamnav/backend/PoseGraphSolver.h"
#include "slamnav/common/MarkedSection.h"

namespace {
using namespace slamnav;

struct Row {
  std::string name;
  std::size_t poses = 0, edges = 0;
  backend::SolveReport ours;
  bench::ReferenceResult ceres, ceres_chordal, mrpt;
  double ceres_chi2 = 0, ceres_chordal_chi2 = 0, mrpt_chi2 = 0;
  bool planar = false;
};

Row runFile(const std::string& path, double mrpt_cap_s) {
  Row row;
  row.name = path.substr(path.find_last_of('/') + 1);
  const backend::GraphFile file = backend::loadGraphFile(path);
  const backend::PoseGraph& g = file.graph;
  row.poses = g.variables().size();
  row.edges = g.factors().size();
  row.planar = g.variables().front().kind == backend::VariableKind::Se2;
  // Best of `repeats` wall times for every solver alike (the machine is shared);
  // one run when Ceres needs more than 5 s.
  std::fprintf(stderr, "%s: ceres...\n", row.name.c_str());
  row.ceres = bench::solveWithCeres(g, 100);
  const int repeats = row.ceres.seconds < 5.0 ? 3 : 1;
  for (int i = 1; i < repeats; ++i) row.ceres.seconds = std::min(row.ceres.seconds, bench::solveWithCeres(g, 100).seconds);
  row.ceres_chi2 = g.chi2(row.ceres.values);
  std::fprintf(stderr, "%s: ours...\n", row.name.c_str());
  row.ours = backend::solvePoseGraph(g, backend::InitParams{}, backend::OptimizerParams{});
  for (int i = 1; i < repeats; ++i)
    row.ours.result.seconds = std::min(row.ours.result.seconds,
                                       backend::solvePoseGraph(g, backend::InitParams{}, backend::OptimizerParams{}).result.seconds);
  backend::PoseGraph chordal = g;
  chordal.setValues(backend::chordalInit(g));
  row.ceres_chordal = bench::solveWithCeres(chordal, 100);
  row.ceres_chordal_chi2 = g.chi2(row.ceres_chordal.values);
  if (row.planar) {
    std::fprintf(stderr, "%s: mrpt (cap %.0f s)...\n", row.name.c_str(), mrpt_cap_s);
    row.mrpt = bench::solveWithMrpt(g, 100, mrpt_cap_s);
    row.mrpt_chi2 = g.chi2(row.mrpt.values);
  }
  return row;
}

struct IncrementalRow {
  std::size_t updates = 0, solves = 0;
  double mean_ms = 0, max_ms = 0, total_s = 0, chi2 = 0, batch_chi2 = 0;
};

IncrementalRow replay(const std::string& path) {
  const backend::GraphFile file = backend::loadGraphFile(path);
  const backend::PoseGraph& g = file.graph;
  backend::IncrementalOptimizer opt;
  IncrementalRow row;
  std::size_t next = 0;
  for (std::size_t f = 0; f < g.factors().size(); ++f) {
    int top = 0;
    for (int v : g.factorVariables(f)) top = std::max(top, v);
    for (; next <= static_cast<std::size_t>(top); ++next) {
      backend::Variable v = g.variables()[next];
      v.fixed = v.fixed || next == 0;
      opt.addVariable(v);
    }
    opt.addFactor(g.factors()[f].factor);
    const backend::UpdateResult r = opt.update();
    row.updates++;
    row.solves += r.solved ? 1 : 0;
    row.total_s += r.seconds;
    row.max_ms = std::max(row.max_ms, 1e3 * r.seconds);
  }
  row.mean_ms = 1e3 * row.total_s / static_cast<double>(row.updates);
  row.chi2 = opt.chi2();
  row.batch_chi2 = backend::solvePoseGraph(g, backend::InitParams{}, backend::OptimizerParams{}).result.final_chi2;
  return row;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof(b), f, v);
  return b;
}

std::string table(const std::vector<Row>& rows, const IncrementalRow& inc, double cap, const std::string& cmd) {
  std::ostringstream o;
  o << "## Pose-graph back end (libs/backend) vs Ceres 2.1 and MRPT levmarq\n\n"
    << "Reproduce: `" << cmd << "` (Release build, single thread: OMP_NUM_THREADS=1, Ceres num_threads=1).\n"
    << "χ² = Σ eᵀΩe, e = [R_aᵀ(t_b − t_a) − t_ab ; rotation error] (2·vec(q) in 3D), the same function for all "
       "solvers. Ours: ini/optimize.ini defaults (initialization=auto: the file's guess when it is already within "
       "the noise, else chordal — column 'init'; LM λ₀=1e-9; eigen_ldlt in 2D, CHOLMOD in 3D). Ceres: LM, SPARSE_NORMAL_CHOLESKY (SuiteSparse), autodiff, default tolerances, 100 "
       "iterations, from the file's guess; 'Ceres+chordal' starts Ceres from our chordal guess. Times include "
       "initialisation and problem set-up. MRPT: optimize_graph_spa_levmarq, 100 iterations, cap "
    << fmt("%.0f", cap)
    << " s. Times for ours and Ceres are the best of 3 runs (1 run when Ceres takes > 5 s); MRPT runs once in a "
       "child process. MRPT/ours compares wall times even though MRPT stops at a higher χ².\n\n"
    << "| file | poses / edges | init | ours χ² | it | s | Ceres χ² | it | s | χ² ours/Ceres | time ours/Ceres | "
       "Ceres+chordal χ² | s | MRPT χ² | MRPT s | MRPT/ours time |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    const auto& u = r.ours.result;
    o << "| " << r.name << " | " << r.poses << " / " << r.edges << " | " << r.ours.initialization << " | " << fmt("%.4f", u.final_chi2) << " | "
      << u.iterations << " | " << fmt("%.3f", u.seconds) << " | " << fmt("%.4f", r.ceres_chi2) << " | "
      << r.ceres.iterations << " | " << fmt("%.3f", r.ceres.seconds) << " | "
      << fmt("%.6f", u.final_chi2 / r.ceres_chi2) << " | " << fmt("%.3f", u.seconds / r.ceres.seconds) << " | "
      << fmt("%.4f", r.ceres_chordal_chi2) << " | " << fmt("%.3f", r.ceres_chordal.seconds) << " | ";
    if (!r.planar) o << "— | — | — |\n";
    else if (!r.mrpt.finished) o << "— | > " << fmt("%.0f", cap) << " | > " << fmt("%.0f", cap / u.seconds) << "× |\n";
    else o << fmt("%.4f", r.mrpt_chi2) << " | " << fmt("%.3f", r.mrpt.seconds) << " | "
           << fmt("%.1f", r.mrpt.seconds / u.seconds) << "× |\n";
  }
  o << "\nIncremental (m3500, replayed edge by edge, one update() per edge, default IncrementalParams): "
    << inc.updates << " updates (" << inc.solves << " with a linear solve, the rest odometry leaves placed exactly), "
    << "mean " << fmt("%.3f", inc.mean_ms) << " ms, max " << fmt("%.1f", inc.max_ms) << " ms, total "
    << fmt("%.2f", inc.total_s) << " s; final χ² " << fmt("%.4f", inc.chi2) << " vs batch "
    << fmt("%.4f", inc.batch_chi2) << " (" << fmt("%+.3f", 100.0 * (inc.chi2 / inc.batch_chi2 - 1.0)) << " %).\n";
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  setenv("OMP_NUM_THREADS", "1", 1);  // CHOLMOD/BLAS single-threaded for every solver
  double cap = 120;
  std::string out = std::string(SLAMNAV_SOURCE_DIR) + "/docs/benchmarks.md";
  std::vector<std::string> files;
  std::string cmd = "build-backend/bin/bench_backend";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--mrpt-cap-s" && i + 1 < argc) cap = std::atof(argv[++i]);
    else if (a == "--out" && i + 1 < argc) out = argv[++i];
    else files.push_back(a);
    if (a.rfind("--", 0) == 0) cmd += " " + a + " " + argv[i];
  }
  const std::string dir = std::string(SLAMNAV_SHARED_DATASETS) + "/posegraph/";
  if (files.empty())
    for (const char* f : {"intel", "m3500_2D", "city10000", "sphere2500", "parking-garage", "torus3D"})
      files.push_back(dir + f + ".g2o.gz");
  else
    for (const auto& f : files) cmd += " " + f;
  std::vector<Row> rows;
  if (std::getenv("BENCH_INCREMENTAL_ONLY")) files.clear();
  for (const auto& f : files) {
    rows.push_back(runFile(f, cap));
    const Row& r = rows.back();
    std::fprintf(stderr, "%s: ours %.4f (%d it, %.3f s)  ceres %.4f (%d it, %.3f s)  mrpt %s %.4f %.3f s\n",
                 r.name.c_str(), r.ours.result.final_chi2, r.ours.result.iterations, r.ours.result.seconds,
                 r.ceres_chi2, r.ceres.iterations, r.ceres.seconds, r.mrpt.termination.c_str(), r.mrpt_chi2,
                 r.mrpt.seconds);
  }
  std::fprintf(stderr, "incremental replay of m3500...\n");
  const IncrementalRow inc = replay(dir + "m3500_2D.g2o.gz");
  const std::string text = table(rows, inc, cap, cmd);
  std::fputs(text.c_str(), stdout);
  common::replaceMarkedSection(out, "backend", text);
  return 0;
}
