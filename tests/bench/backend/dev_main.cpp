#include <cstdio>
#include <iostream>

#include "slamnav/backend/GraphFileIo.h"
#include "CeresReference.h"
#include "slamnav/backend/PoseGraphSolver.h"

using namespace slamnav;
int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    auto gf = backend::loadGraphFile(argv[i]);
    for (auto& w : gf.warnings) std::cerr << w << "\n";
    if (getenv("CERES")) {
      auto c = bench::solveWithCeres(gf.graph, 100);
      std::printf("CERES %s: %.6f it %d %s %.3fs\n", argv[i], gf.graph.chi2(c.values), c.iterations, c.termination.c_str(), c.seconds);
    }
    if (getenv("ONLY_CERES")) continue;
    for (std::string init : {std::string(getenv("INIT") ? getenv("INIT") : "file")}) {
      for (std::string solver : {std::string(getenv("SOLVER") ? getenv("SOLVER") : "cholmod")}) {
        backend::OptimizerParams p;
        p.linear_solver = solver;
        if (getenv("ALG")) p.algorithm = getenv("ALG");
        if (getenv("LAMBDA")) p.initial_lambda = atof(getenv("LAMBDA"));
        backend::InitParams ip;
        ip.initialization = init;
        auto r = backend::solvePoseGraph(gf.graph, ip, p);
        std::printf("%s %s %s: file chi2 %.4g init %.6g -> %.6f it %d %s %.3fs (init %.3fs)\n", argv[i], init.c_str(),
                    solver.c_str(), r.file_chi2, r.result.initial_chi2, r.result.final_chi2, r.result.iterations,
                    backend::terminationName(r.result.termination), r.result.seconds, r.init_seconds);
      }
    }
  }
}
