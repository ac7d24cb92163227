// slamnav optimize: read a pose graph (g2o / TORO, plain or .gz), pick the
// initial guess, optimise, write the optimised g2o and effective.ini beside it.
#include <cstdio>
#include <iostream>

#include "Command.h"
#include "slamnav/backend/GraphFileIo.h"
#include "slamnav/backend/PoseGraphSolver.h"
#include "slamnav/backend/RobustParams.h"
#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Json.h"
#include "slamnav/backend/OptimizeConfig.h"
#include "slamnav/config/Loader.h"

namespace {
using namespace slamnav;

std::string directoryOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

void printReport(const backend::GraphFile& file, const backend::SolveReport& rep, bool json) {
  const auto& r = rep.result;
  const std::size_t nv = file.graph.variables().size(), ne = file.graph.factors().size();
  if (!json) {
    std::printf("vertices %zu  edges %zu  (chained %zu)\n", nv, ne, file.chained);
    std::printf("chi2 file %.6g  after %s init %.6g  final %.6f\n", rep.file_chi2, rep.initialization.c_str(),
                r.initial_chi2, r.final_chi2);
    std::printf("iterations %d  termination %s  seconds %.3f  (init %.3f, solver %s)\n", r.iterations,
                backend::terminationName(r.termination), r.seconds, rep.init_seconds, r.linear_solver.c_str());
    return;
  }
  common::Json j = common::Json::object();
  j["vertices"] = nv;
  j["edges"] = ne;
  j["chained"] = file.chained;
  j["file_chi2"] = rep.file_chi2;
  j["initialization"] = rep.initialization;
  j["initial_chi2"] = r.initial_chi2;
  j["final_chi2"] = r.final_chi2;
  j["iterations"] = r.iterations;
  j["termination"] = backend::terminationName(r.termination);
  j["converged"] = backend::converged(r.termination);
  j["seconds"] = r.seconds;
  j["linear_solver"] = r.linear_solver;
  j["warnings"] = file.warnings.size() + r.warnings.size();
  std::printf("%s\n", j.dump().c_str());
}

int runOptimize(const app::Args& raw) {
  const auto args = raw.parse({"input", "output", "config"}, {"json"});
  const std::string input = args.required("input");
  const std::string output = args.required("output");
  config::Loader loader;
  if (const auto path = args.option("config")) loader = config::Loader(config::IniFile::load(*path));
  const backend::OptimizeConfig cfg = backend::loadOptimizeConfig(loader);

  backend::GraphFile file = backend::loadGraphFile(input, cfg.input);
  backend::applyRobustKernels(file.graph, cfg.robust);
  const backend::SolveReport report = backend::solvePoseGraph(file.graph, cfg.initialization, cfg.optimizer);
  for (const auto& w : file.warnings) std::cerr << "warning: " << w << "\n";
  for (const auto& w : report.result.warnings) std::cerr << "warning: " << w << "\n";

  backend::PoseGraph optimized = file.graph;
  optimized.setValues(report.result.values);
  common::ensureDirectory(directoryOf(output));
  backend::saveG2oFile(output, optimized);
  loader.effective().save(directoryOf(output) + "/effective.ini");
  printReport(file, report, args.flag("json"));
  return report.result.termination == backend::Termination::LinearSolverFailed ? 1 : 0;
}

}  // namespace

SLAMNAV_COMMAND("optimize", "optimise a pose graph (g2o / TORO) with LM or GN",
                "optimize --input IN.g2o[.gz] --output OUT.g2o [--config ini/optimize.ini] [--json]", runOptimize);
