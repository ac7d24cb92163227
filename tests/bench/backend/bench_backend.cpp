// Pose-graph benchmark: on each shared g2o file, in one run and single-threaded,
// our optimiser (default ini/optimize.ini settings), Ceres 2.1 (same residuals,
// LM + SPARSE_NORMAL_CHOLESKY from the file's guess, and from our chordal guess),
// and MRPT's levmarq (2D, time-capped); then M3500, Intel, City10000 and Sphere2500
// replayed edge by edge through the incremental optimiser (partial and full
// re-factorisation) and a periodic batch re-solve. Writes the <!-- backend -->
// section of docs/benchmarks.md (BENCH_INCREMENTAL_ONLY=1: only its nested
// <!-- backend-incremental --> part; BENCH_BATCH_ONLY=1: only the batch table, the
// incremental part kept as it is in the file).
//
//   build-backend/bin/bench_backend [--mrpt-cap-s 120] [--replay-cap-s 300] [--batch-every 100]
//                                   [--out docs/benchmarks.md] [FILES...]
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "CeresReference.h"
#include "IncrementalReplay.h"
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
    // Best of 3 like ours and Ceres when one run is under 5 s.
    for (int i = 1; i < 3 && row.mrpt.finished && row.mrpt.seconds < 5.0; ++i) {
      const bench::ReferenceResult again = bench::solveWithMrpt(g, 100, mrpt_cap_s);
      if (again.finished && again.seconds < row.mrpt.seconds) row.mrpt = again;
    }
    row.mrpt_chi2 = g.chi2(row.mrpt.values);
  }
  return row;
}

struct ReplayRow {
  std::string name;
  double batch_chi2 = 0;
  std::vector<bench::ReplayStats> contenders;
};

struct Contender {
  std::string label;
  backend::IncrementalParams params;
};

/// The incremental contenders, in table order; the first is the default the ratios refer to.
std::vector<Contender> contenders() {
  const backend::IncrementalParams d;
  backend::IncrementalParams column = d, budget = d, full = d, wildfire = d;
  wildfire.wildfire_threshold = 1e-3;
  column.factorization = "column";
  budget.max_update_columns = 200;
  full.factorization = "full";
  if (const char* x = std::getenv("BENCH_TRY")) {  // profiling: "key=value,..." on top of the defaults, one contender
    backend::IncrementalParams t = d;
    std::stringstream list(x);
    for (std::string kv; std::getline(list, kv, ',');) {
      const std::string k = kv.substr(0, kv.find('=')), v = kv.substr(kv.find('=') + 1);
      if (k == "full_relinearize_every") t.full_relinearize_every = std::atoi(v.c_str());
      else if (k == "wildfire_threshold") t.wildfire_threshold = std::atof(v.c_str());
      else if (k == "relinearize_threshold") t.relinearize_threshold = std::atof(v.c_str());
      else if (k == "factorization") t.factorization = v;
      else if (k == "max_update_columns") t.max_update_columns = std::atoi(v.c_str());
    }
    return {{std::string("try ") + x, t}};
  }
  return {{"partial (defaults)", d},
          {"partial, wildfire_threshold=0.001", wildfire},
          {"partial, max_update_columns=200", budget},
          {"column partial (session 3)", column},
          {"full", full}};
}

ReplayRow replayFile(const std::string& path, int batch_every, double cap_s) {
  ReplayRow row;
  row.name = path.substr(path.find_last_of('/') + 1);
  const backend::GraphFile file = backend::loadGraphFile(path);
  row.batch_chi2 = backend::solvePoseGraph(file.graph, backend::InitParams{}, backend::OptimizerParams{}).result.final_chi2;
  for (const Contender& c : contenders()) {
    std::fprintf(stderr, "%s: incremental replay, %s...\n", row.name.c_str(), c.label.c_str());
    row.contenders.push_back(bench::replayIncremental(file.graph, c.params, c.label, cap_s));
    const auto& r = row.contenders.back();
    std::fprintf(stderr, "  mean %.3f ms, p95 %.3f, max %.1f, columns/solve %.1f, back-substituted/solve %.1f\n",
                 r.mean_ms(), r.percentile_ms(0.95), r.max_ms(), r.eliminated / std::max<double>(1, r.solves),
                 r.back_substituted / std::max<double>(1, r.solves));
    const auto& t = r.timing;
    std::fprintf(stderr,
                 "  per solve ms: relinearize %.3f, order %.3f, symbolic %.3f, assemble %.3f, numeric %.3f, "
                 "back-substitute %.3f, chi2 %.3f, rest %.3f; cliques/solve %.1f\n",
                 1e3 * t.relinearize / std::max<double>(1, r.solves), 1e3 * t.order / std::max<double>(1, r.solves),
                 1e3 * t.symbolic / std::max<double>(1, r.solves), 1e3 * t.assemble / std::max<double>(1, r.solves),
                 1e3 * t.numeric / std::max<double>(1, r.solves),
                 1e3 * t.back_substitute / std::max<double>(1, r.solves), 1e3 * t.chi2 / std::max<double>(1, r.solves),
                 1e3 * (r.total_s - t.relinearize - t.order - t.symbolic - t.assemble - t.numeric - t.back_substitute -
                        t.chi2) / std::max<double>(1, r.solves),
                 r.cliques / std::max<double>(1, r.solves));
    if (std::getenv("BENCH_PARTIAL_ONLY")) break;
  }
  if (std::getenv("BENCH_PARTIAL_ONLY")) return row;  // profiling: the first contender only
  std::fprintf(stderr, "%s: batch LM every %d updates...\n", row.name.c_str(), batch_every);
  row.contenders.push_back(bench::replayBatchEvery(file.graph, batch_every, cap_s));
  return row;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof(b), f, v);
  return b;
}

std::string table(const std::vector<Row>& rows, double cap, const std::string& cmd) {
  std::ostringstream o;
  o << "## Pose-graph back end (libs/backend) vs Ceres 2.1 and MRPT levmarq\n\n"
    << "Reproduce: `" << cmd << "` (Release build, single thread: OMP_NUM_THREADS=1, Ceres num_threads=1; the "
       "whole bench, this table and the incremental replay below, takes about 15 min on the idle machine, most of it "
       "the replay contenders that run into their cap). This table only, keeping the incremental part as it is: `BENCH_BATCH_ONLY=1 "
    << cmd << "` (about 3 min idle: Ceres on torus3D alone takes 30 s per run).\n"
    << "χ² = Σ eᵀΩe, e = [R_aᵀ(t_b − t_a) − t_ab ; rotation error] (2·vec(q) in 3D), the same function for all "
       "solvers. Ours: ini/optimize.ini defaults (initialization=auto: the file's guess when it is already within "
       "the noise, else chordal — column 'init'; LM λ₀=1e-9; H laid out once in a block-level AMD order, Eigen simplicial LDLᵀ on it as given in 2D, CHOLMOD supernodal in 3D; 'it' = steps, '(f)' = numeric factorisations: the last step near the optimum is a chord step on the previous factorisation). Ceres: LM, SPARSE_NORMAL_CHOLESKY (SuiteSparse), autodiff, default tolerances, 100 "
       "iterations, from the file's guess; 'Ceres+chordal' starts Ceres from our chordal guess. Times include "
       "initialisation and problem set-up. MRPT: optimize_graph_spa_levmarq (its default parameters, max_iterations = 100; 'MRPT it' = its num_iters), from the file's guess, cap "
    << fmt("%.0f", cap)
    << " s; its time is that one call on a CNetworkOfPoses2DInf already built (graph conversion and process start "
       "not counted), while ours includes the initialisation choice (χ² of the file's guess, chordal when used), building "
       "H's pattern and ordering, and the final χ²: the scope is the same or wider for us. Times for ours and Ceres are the best of 3 runs (1 run when Ceres takes > 5 s); MRPT runs in a "
       "child process, best of 3 when one run takes < 5 s (else once). MRPT/ours compares wall times even though "
       "MRPT stops at a higher χ². The machine is shared with other jobs: times compare within one run.\n\n"
    << "| file | poses / edges | init | ours χ² | it | s | Ceres χ² | it | s | χ² ours/Ceres | time ours/Ceres | "
       "Ceres+chordal χ² | s | MRPT χ² | MRPT it | MRPT s | MRPT/ours time |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    const auto& u = r.ours.result;
    o << "| " << r.name << " | " << r.poses << " / " << r.edges << " | " << r.ours.initialization << " | " << fmt("%.4f", u.final_chi2) << " | "
      << u.iterations << " (" << u.factorizations << ") | " << fmt("%.3f", u.seconds) << " | " << fmt("%.4f", r.ceres_chi2) << " | "
      << r.ceres.iterations << " | " << fmt("%.3f", r.ceres.seconds) << " | "
      << fmt("%.6f", u.final_chi2 / r.ceres_chi2) << " | " << fmt("%.3f", u.seconds / r.ceres.seconds) << " | "
      << fmt("%.4f", r.ceres_chordal_chi2) << " | " << fmt("%.3f", r.ceres_chordal.seconds) << " | ";
    if (!r.planar) o << "— | — | — | — |\n";
    else if (!r.mrpt.finished) o << "— | — | > " << fmt("%.0f", cap) << " | > " << fmt("%.0f", cap / u.seconds) << "× |\n";
    else o << fmt("%.4f", r.mrpt_chi2) << " | " << r.mrpt.iterations << " | " << fmt("%.3f", r.mrpt.seconds) << " | "
           << fmt("%.1f", r.mrpt.seconds / u.seconds) << "× |\n";
  }
  return o.str();
}

std::string replayTable(const std::vector<ReplayRow>& rows, int batch_every, double cap_s, const std::string& cmd) {
  const backend::IncrementalParams d;
  std::ostringstream o;
  o << "### Incremental mode: edge-by-edge replay\n\n"
    << "Reproduce: `" << cmd << "` (this table only: `BENCH_INCREMENTAL_ONLY=1 " << cmd << "`). "
    << "Each file's edges in the order a front end adds them (by their newest pose; City10000 lists all odometry "
       "first), the poses added just before their first edge (the first one fixed), "
       "one update per edge; times are wall time of add + update, single thread, all contenders in the same run. "
       "'partial (defaults)' = default IncrementalParams: the Cholesky factor is kept in cliques (relaxed "
       "fundamental supernodes); the affected cliques (changed columns, their elimination-tree ancestors, whole "
       "cliques) are re-ordered by CAMD (newest variables last) and re-eliminated multifrontally with dense "
       "kernels, every untouched subtree entering through its root clique's cached update matrix; wildfire "
       "back-substitution over the clique tree (threshold " << fmt("%g", d.wildfire_threshold) << "), fluid "
       "re-linearisation of variables whose Δ exceeds relinearize_threshold = " << fmt("%g", d.relinearize_threshold)
    << " (GTSAM's default), and the periodic full re-linearisation spread over " << d.full_relinearize_every
    << " solving updates (a slice of n/" << d.full_relinearize_every << " variables each, those whose Δ exceeds "
       "a tenth of relinearize_threshold). "
       "'wildfire_threshold=0.001' = the same with GTSAM's default wildfire threshold (back-substitution and χ² "
       "bookkeeping stop at 1 mm / 1 mrad changes instead of 0.1). "
       "'max_update_columns=200' = re-linearisations that would re-eliminate more than 200 columns wait for the "
       "next solve (the new factors' own columns are never deferred); 'column partial (session 3)' = "
       "factorization=column, last session's default: left-looking per block column re-elimination of the "
       "changed columns and their ancestors (every descendant column with a row in the set is read), the "
       "periodic slice taking every variable with Δ above the wildfire threshold; 'full' = H rebuilt and the "
       "whole system re-factorised every solving update; 'batch LM every " << batch_every << "' = leaves placed "
       "by composition and a batch LM re-solve from the current estimate every " << batch_every << " updates and "
       "after the last. "
       "first/last 20 % = mean over the first and the last fifth of the updates; cols/solve = block columns "
       "re-eliminated per solving update (first / last fifth); span = mean newest − oldest pose index of the edges "
       "that caused a solve (first / last fifth). χ² vs batch = final χ² against the batch optimum of the whole file. "
       "Contenders stop after " << fmt("%.0f", cap_s) << " s of updates ('stopped'). The machine is shared with "
       "other jobs (2 cores): absolute times vary between runs, the contenders compare within one run.\n\n"
    << "| file | contender | updates | solves | mean ms | p50 ms | p95 ms | max ms | total s | first 20 % ms | "
       "last 20 % ms | cols/solve first / last | span first / last | final χ² | χ² vs batch |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ReplayRow& r : rows)
    for (const bench::ReplayStats& c : r.contenders) {
      o << "| " << r.name << " | " << c.contender << " | " << c.updates << (c.finished ? "" : " (stopped)") << " | "
        << c.solves << " | " << fmt("%.3f", c.mean_ms()) << " | " << fmt("%.3f", c.percentile_ms(0.5)) << " | "
        << fmt("%.3f", c.percentile_ms(0.95)) << " | " << fmt("%.1f", c.max_ms()) << " | " << fmt("%.2f", c.total_s)
        << " | " << fmt("%.3f", c.bucket_mean_ms(0, 0.2)) << " | " << fmt("%.3f", c.bucket_mean_ms(0.8, 1.0)) << " | ";
      if (c.columns.empty()) o << "— | ";
      else o << fmt("%.0f", c.bucket_columns(0, 0.2)) << " / " << fmt("%.0f", c.bucket_columns(0.8, 1.0)) << " | ";
      if (c.columns.empty()) o << "— | ";
      else o << fmt("%.0f", c.bucket_span(0, 0.2)) << " / " << fmt("%.0f", c.bucket_span(0.8, 1.0)) << " | ";
      if (c.finished)
        o << fmt("%.4f", c.chi2) << " | " << fmt("%+.4f", 100.0 * (c.chi2 / r.batch_chi2 - 1.0)) << " % |\n";
      else
        o << "— | — |\n";
    }
  o << "\nRatios to 'partial (defaults)' (mean / p95 / max; > 1: the default is faster):";
  for (const ReplayRow& r : rows) {
    const auto& p = r.contenders[0];
    o << "\n- " << r.name << ":";
    for (std::size_t k = 1; k < r.contenders.size(); ++k) {
      const auto& c = r.contenders[k];
      o << " " << c.contender << " " << fmt("%.2f", c.mean_ms() / p.mean_ms()) << "× / "
        << fmt("%.2f", c.percentile_ms(0.95) / p.percentile_ms(0.95)) << "× / " << fmt("%.2f", c.max_ms() / p.max_ms())
        << "×" << (c.finished ? "" : " (stopped early)") << ";";
    }
    o << " default last/first 20 % mean " << fmt("%.1f", p.bucket_mean_ms(0.8, 1.0) / p.bucket_mean_ms(0, 0.2)) << "×";
  }
  o << "\n";
  return o.str();
}

/// The current text of the nested <!-- backend-incremental --> section of `path` ("" if absent).
std::string currentIncremental(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str(), begin = "<!-- BEGIN backend-incremental -->\n",
                    end = "<!-- END backend-incremental -->";
  const std::size_t a = text.find(begin), b = text.find(end);
  if (a == std::string::npos || b == std::string::npos || b < a) return "";
  return text.substr(a + begin.size(), b - a - begin.size());
}

}  // namespace

int main(int argc, char** argv) {
  setenv("OMP_NUM_THREADS", "1", 1);  // CHOLMOD/BLAS single-threaded for every solver
  double cap = 120, replay_cap = 300;
  int batch_every = 100;
  std::string out = std::string(SLAMNAV_SOURCE_DIR) + "/docs/benchmarks.md";
  std::vector<std::string> files;
  std::string cmd = "build-backend/bin/bench_backend";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--mrpt-cap-s" && i + 1 < argc) cap = std::atof(argv[++i]);
    else if (a == "--out" && i + 1 < argc) out = argv[++i];
    else if (a == "--replay-cap-s" && i + 1 < argc) replay_cap = std::atof(argv[++i]);
    else if (a == "--batch-every" && i + 1 < argc) batch_every = std::atoi(argv[++i]);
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
  const bool incremental_only = std::getenv("BENCH_INCREMENTAL_ONLY") != nullptr;
  const bool batch_only = std::getenv("BENCH_BATCH_ONLY") != nullptr;
  if (incremental_only) files.clear();
  for (const auto& f : files) {
    rows.push_back(runFile(f, cap));
    const Row& r = rows.back();
    std::fprintf(stderr, "%s: ours %.4f (%d it, %.3f s)  ceres %.4f (%d it, %.3f s)  mrpt %s %.4f %.3f s\n",
                 r.name.c_str(), r.ours.result.final_chi2, r.ours.result.iterations, r.ours.result.seconds,
                 r.ceres_chi2, r.ceres.iterations, r.ceres.seconds, r.mrpt.termination.c_str(), r.mrpt_chi2,
                 r.mrpt.seconds);
  }
  std::vector<ReplayRow> replays;
  std::vector<std::string> replay_files = {"m3500_2D", "intel", "city10000", "sphere2500"};
  if (batch_only) {  // the batch table only; the incremental subsection stays as it is in the file
    const std::string text = table(rows, cap, cmd) + "\n<!-- BEGIN backend-incremental -->\n" +
                             currentIncremental(out) + "<!-- END backend-incremental -->\n";
    std::fputs(text.c_str(), stdout);
    common::replaceMarkedSection(out, "backend", text);
    return 0;
  }
  if (const char* only = std::getenv("BENCH_REPLAY_FILES")) {  // e.g. "m3500_2D,intel" (profiling; table not written)
    replay_files.clear();
    std::stringstream list(only);
    for (std::string f; std::getline(list, f, ',');) replay_files.push_back(f);
  }
  for (const auto& f : replay_files) replays.push_back(replayFile(dir + f + ".g2o.gz", batch_every, replay_cap));
  const std::string inc = replayTable(replays, batch_every, replay_cap, cmd);
  if (std::getenv("BENCH_REPLAY_FILES")) {
    std::fputs(inc.c_str(), stdout);
  } else if (incremental_only) {
    std::fputs(inc.c_str(), stdout);
    common::replaceMarkedSection(out, "backend-incremental", inc);
  } else {
    const std::string text = table(rows, cap, cmd) + "\n<!-- BEGIN backend-incremental -->\n" + inc +
                             "<!-- END backend-incremental -->\n";
    std::fputs(text.c_str(), stdout);
    common::replaceMarkedSection(out, "backend", text);
  }
  return 0;
}
