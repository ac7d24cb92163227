#include "slamnav/eval/Relations.h"

#include <cmath>
#include <cstdio>

#include "NumericLines.h"
#include "slamnav/common/Error.h"

namespace slamnav::eval {

using common::InputError;

std::vector<Relation> parseRelations(const std::string& text, const std::string& name) {
  std::vector<Relation> out;
  for (const auto& l : detail::numericLines(text, name)) {
    detail::expectCount(l, 8, name, "stamp1 stamp2 x y z roll pitch yaw");
    const auto& v = l.values;
    if (std::abs(v[4]) > 1e-9 || std::abs(v[5]) > 1e-9 || std::abs(v[6]) > 1e-9)
      throw InputError(name, InputError::kNoRecord,
                       "line " + std::to_string(l.line) + ": non-planar relation (z, roll, pitch must be 0)");
    out.push_back({v[0], v[1], common::Pose2(v[2], v[3], v[7]), l.line});
  }
  return out;
}

std::vector<Relation> readRelations(const std::string& path) {
  return parseRelations(detail::readWholeFile(path), path);
}

RelationsResult computeRelationsError(const Trajectory& est, const std::vector<Relation>& relations,
                                      const LookupTolerance& tol) {
  RelationsResult r;
  r.relations = relations.size();
  std::vector<double>& t_err = r.translation_errors_m;
  std::vector<double>& r_err = r.rotation_errors_deg;
  for (std::size_t k = 0; k < relations.size(); ++k) {
    const Relation& rel = relations[k];
    const auto T_w_1 = est.planarAt(rel.stamp1_s, tol);
    const auto T_w_2 = est.planarAt(rel.stamp2_s, tol);
    if (!T_w_1 || !T_w_2) {
      ++r.missed;
      continue;
    }
    // Pose2 keeps yaw wrapped to (-pi, pi], so a relation across +-180 deg is handled.
    const common::Pose2 E = rel.T_1_2.inverse() * common::between(*T_w_1, *T_w_2);
    r.used_relations.push_back(k);
    t_err.push_back(E.translation().norm());
    r_err.push_back(std::abs(common::wrapAngle(E.yaw)) * 180.0 / M_PI);
  }
  r.used = t_err.size();
  for (std::size_t i = 0; i < t_err.size(); ++i) {
    r.translation_sq_mean_m2 += t_err[i] * t_err[i] / double(r.used);
    r.rotation_sq_mean_deg2 += r_err[i] * r_err[i] / double(r.used);
  }
  r.translation_m = errorStats(t_err);
  r.rotation_deg = errorStats(r_err);
  return r;
}

std::string formatRelationErrors(const RelationsResult& result, const std::vector<Relation>& relations) {
  std::string out = "# stamp1 stamp2 translation_error_m rotation_error_deg\n";
  char buf[160];
  for (std::size_t i = 0; i < result.used_relations.size(); ++i) {
    const Relation& rel = relations[result.used_relations[i]];
    std::snprintf(buf, sizeof buf, "%.6f %.6f %.6f %.4f\n", rel.stamp1_s, rel.stamp2_s,
                  result.translation_errors_m[i], result.rotation_errors_deg[i]);
    out += buf;
  }
  return out;
}

}  // namespace slamnav::eval
