#include "slamnav/eval/Relations.h"

#include <cmath>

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
  std::vector<double> t_err, r_err;
  for (const auto& rel : relations) {
    const auto T_w_1 = est.planarAt(rel.stamp1_s, tol);
    const auto T_w_2 = est.planarAt(rel.stamp2_s, tol);
    if (!T_w_1 || !T_w_2) {
      ++r.missed;
      continue;
    }
    // Pose2 keeps yaw wrapped to (-pi, pi], so a relation across +-180 deg is handled.
    const common::Pose2 E = rel.T_1_2.inverse() * common::between(*T_w_1, *T_w_2);
    t_err.push_back(E.translation().norm());
    r_err.push_back(std::abs(common::wrapAngle(E.yaw)) * 180.0 / M_PI);
  }
  r.used = t_err.size();
  for (std::size_t i = 0; i < t_err.size(); ++i) {
    r.translation_sq_mean_m2 += t_err[i] * t_err[i] / double(r.used);
    r.rotation_sq_mean_deg2 += r_err[i] * r_err[i] / double(r.used);
  }
  r.translation_m = errorStats(std::move(t_err));
  r.rotation_deg = errorStats(std::move(r_err));
  return r;
}

}  // namespace slamnav::eval
