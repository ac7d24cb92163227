#include "slamnav/eval/Evaluation.h"

#include <cmath>
#include <cstdio>

namespace slamnav::eval {

EvalReport evaluate(const Trajectory& est, const std::optional<Trajectory>& gt,
                    const std::optional<std::vector<Relation>>& relations, const EvalParams& params) {
  EvalReport report;
  if (gt) {
    report.ate = computeAte(est, *gt, params.ate());
    if (report.ate->ok()) report.rpe = computeRpe(est, *gt, report.ate->pairs, params.rpe());
  }
  if (relations) report.relations = computeRelationsError(est, *relations, params.relationLookup());
  return report;
}

namespace {
std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

std::string statsJson(const ErrorStats& s) {
  return fmt("{\"count\": %.0f, \"rmse\": %.6g, \"mean\": %.6g, ", double(s.count), s.rmse, s.mean) +
         fmt("\"median\": %.6g, \"std\": %.6g, \"max\": %.6g}", s.median, s.std, s.max);
}
}  // namespace

namespace {
std::string ateText(const AteResult& a) {
  std::string out = fmt("associated poses: %.0f of %.0f estimated, %.0f ground truth\n", double(a.pairs.size()),
                        double(a.est_poses), double(a.gt_poses));
  if (!a.ok()) return out + "ATE: failed: " + toString(a.status) + "\n";
  out += std::string("ATE alignment: ") + toString(a.alignment) + "\n";
  out += fmt("ATE RMSE: %.4f m (mean %.4f, median %.4f, max %.4f)\n", a.translation_m.rmse, a.translation_m.mean,
             a.translation_m.median, a.translation_m.max);
  out += fmt("ATE rotation RMSE: %.3f deg\n", a.rotation_deg.rmse);
  return out + fmt("alignment T_gt_est: x %.4f y %.4f yaw %.3f deg", a.T_gt_est.x, a.T_gt_est.y,
                   a.T_gt_est.yaw * 180 / M_PI) +
         (std::abs(a.scale - 1.0) > 1e-9 ? fmt(" scale %.5f\n", a.scale) : std::string("\n"));
}
}  // namespace

std::string formatText(const EvalReport& r) {
  std::string out = r.ate ? ateText(*r.ate) : "";
  for (const auto& e : r.rpe)
    out += "RPE " + e.label() +
           fmt(": trans RMSE %.4f m, rot RMSE %.3f deg (%.0f pairs)", e.translation_m.rmse, e.rotation_deg.rmse,
               double(e.translation_m.count)) +
           (e.unit == RpeResult::Unit::Metres ? fmt(", drift %.2f %%\n", e.translation_pct.mean) : "\n");
  if (r.relations) {
    const auto& k = *r.relations;
    out += fmt("relations: %.0f of %.0f used (%.0f missed)\n", double(k.used), double(k.relations), double(k.missed));
    out += fmt("relations translational error: %.4f +- %.4f m\n", k.translation_m.mean, k.translation_m.std);
    out += fmt("relations rotational error: %.3f +- %.3f deg\n", k.rotation_deg.mean, k.rotation_deg.std);
  }
  return out;
}

std::string formatAteErrors(const AteResult& ate, const Trajectory& gt) {
  std::string out = "# gt_stamp translation_error_m rotation_error_deg (after alignment)\n";
  char buf[128];
  for (std::size_t k = 0; k < ate.translation_errors_m.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%.6f %.6f %.4f\n", gt[ate.pairs[k].gt].stamp_s, ate.translation_errors_m[k],
                  ate.rotation_errors_deg[k]);
    out += buf;
  }
  return out;
}

std::string formatJson(const EvalReport& r) {
  std::string out = "{";
  if (r.ate) {
    const auto& a = *r.ate;
    out += "\"ate\": {\"status\": \"" + std::string(toString(a.status)) + "\", \"alignment\": \"" +
           toString(a.alignment) + "\", ";
    out += fmt("\"est_poses\": %.0f, \"gt_poses\": %.0f, \"associated\": %.0f, ", double(a.est_poses),
               double(a.gt_poses), double(a.pairs.size()));
    out += fmt("\"T_gt_est\": [%.6f, %.6f, %.6f], \"scale\": %.6g, ", a.T_gt_est.x, a.T_gt_est.y, a.T_gt_est.yaw,
               a.scale);
    out += "\"translation_m\": " + statsJson(a.translation_m) + ", \"rotation_deg\": " + statsJson(a.rotation_deg) +
           "}";
  }
  if (!r.rpe.empty()) {
    out += std::string(out.size() > 1 ? ", " : "") + "\"rpe\": [";
    for (std::size_t i = 0; i < r.rpe.size(); ++i) {
      const auto& e = r.rpe[i];
      out += std::string(i ? ", " : "") + "{\"unit\": \"" +
             (e.unit == RpeResult::Unit::Steps ? "steps" : "m") + "\", " + fmt("\"delta\": %g, ", e.delta) +
             "\"translation_m\": " + statsJson(e.translation_m) + ", \"rotation_deg\": " + statsJson(e.rotation_deg) +
             (e.unit == RpeResult::Unit::Metres ? ", \"translation_pct\": " + statsJson(e.translation_pct) : "") + "}";
    }
    out += "]";
  }
  if (r.relations) {
    const auto& k = *r.relations;
    out += std::string(out.size() > 1 ? ", " : "") + "\"relations\": {";
    out += fmt("\"relations\": %.0f, \"used\": %.0f, \"missed\": %.0f, ", double(k.relations), double(k.used),
               double(k.missed));
    out += "\"translation_m\": " + statsJson(k.translation_m) + ", \"rotation_deg\": " + statsJson(k.rotation_deg);
    out += fmt(", \"translation_sq_mean_m2\": %.6g, \"rotation_sq_mean_deg2\": %.6g}", k.translation_sq_mean_m2,
               k.rotation_sq_mean_deg2);
  }
  return out + "}\n";
}

}  // namespace slamnav::eval
