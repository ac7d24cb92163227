// slamnav eval: ATE / RPE of an estimated TUM trajectory against a ground truth,
// and the Kümmerle relations metric against a .relations file.
#include <filesystem>
#include <iostream>
#include <optional>

#include "Command.h"
#include "slamnav/common/AtomicFile.h"
#include "slamnav/common/Error.h"
#include "slamnav/config/Loader.h"
#include "slamnav/eval/Evaluation.h"
#include "slamnav/eval/TrajectoryPlot.h"
#include "slamnav/eval/PlanarTextFile.h"

namespace {
using namespace slamnav;

eval::EvalParams loadParams(const app::Args& args, config::Loader& loader) {
  eval::EvalParams params;
  if (const auto path = args.option("config")) loader = config::Loader(config::IniFile::load(*path));
  params = loader.load<eval::EvalParams>("eval");
  if (const auto dt = args.number("max-dt")) {
    if (!(*dt > 0)) throw common::UsageError("eval: --max-dt must be positive");
    params.max_stamp_diff_s = *dt;
  }
  if (const auto a = args.option("align")) {
    if (*a != "planar" && *a != "se3" && *a != "sim3" && *a != "none")
      throw common::UsageError("eval: --align must be planar, se3, sim3 or none");
    params.alignment = *a;
  }
  config::SectionWriter record(loader.effective(), "eval");  // effective.ini shows the command-line overrides
  params.visit(record);
  loader.finish();
  return params;
}

// A `slamnav map` output folder stands for its trajectory.tum.
std::string trajectoryPath(const std::string& path) {
  return std::filesystem::is_directory(path) ? path + "/trajectory.tum" : path;
}

int runEval(const app::Args& raw) {
  const auto args = raw.parse({"est", "gt", "relations", "plot", "config", "out", "max-dt", "align", "est-format", "gt-format"}, {"json"});
  const auto est_path = trajectoryPath(args.required("est"));
  const auto gt_path = args.option("gt");
  const auto rel_path = args.option("relations");
  if (!gt_path && !rel_path) throw common::UsageError("eval: give --gt, --relations or both");
  if (args.option("plot") && !gt_path) throw common::UsageError("eval: --plot needs --gt");

  config::Loader loader;
  const eval::EvalParams params = loadParams(args, loader);

  const eval::Trajectory est = eval::readTrajectory(est_path, args.option("est-format").value_or("tum"));
  std::optional<eval::Trajectory> gt;
  if (gt_path) gt = eval::readTrajectory(*gt_path, args.option("gt-format").value_or("tum"));
  std::optional<std::vector<eval::Relation>> relations;
  if (rel_path) relations = eval::readRelations(*rel_path);

  const eval::EvalReport report = eval::evaluate(est, gt, relations, params);
  const std::string json = eval::formatJson(report);
  std::cout << (args.flag("json") ? json : eval::formatText(report));

  if (const auto out = args.option("out")) {
    common::ensureDirectory(*out);
    common::writeFileAtomically(*out + "/eval.json", json);
    if (report.ate && report.ate->ok())
      common::writeFileAtomically(*out + "/ate_errors.txt", eval::formatAteErrors(*report.ate, *gt));
    if (report.relations)
      common::writeFileAtomically(*out + "/relation_errors.txt",
                                  eval::formatRelationErrors(*report.relations, *relations));
    loader.effective().save(*out + "/effective.ini");
  }
  if (const auto plot = args.option("plot")) {
    if (!report.ate->ok()) throw common::Error(*plot + ": no plot, ATE failed: " + toString(report.ate->status));
    eval::writeTrajectoryPlot(*plot, est, *gt, *report.ate);
  }
  if (report.ate && !report.ate->ok()) return 1;
  if (report.relations && report.relations->used == 0) return 1;
  return 0;
}
}  // namespace

SLAMNAV_COMMAND("eval", "trajectory accuracy: ATE, RPE, relations metric",
                "eval --est EST.tum|MAP_OUT_DIR [--gt GT.tum] [--relations FILE.relations] [--plot out.png] "
                "[--est-format|--gt-format tum|xyyaw] [--config eval.ini] [--max-dt S] [--align planar|se3|sim3|none] "
                "[--out DIR] [--json]",
                runEval);
