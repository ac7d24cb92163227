#include "slamnav/io/ReportFormat.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "slamnav/common/Json.h"
#include "slamnav/io/ImuRateCheck.h"

namespace slamnav::io {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr std::size_t kTextIssues = 20;

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

bool hasPoints(const LabelStats& s) { return s.kind == SensorKind::Scan2D || s.kind == SensorKind::Cloud3D; }

void labelText(std::ostringstream& o, const LabelStats& s) {
  o << s.label << "  [" << sensorKindName(s.kind) << ", " << s.obs_class << "]\n";
  o << "  count " << s.delivered << " delivered of " << s.read << " read";
  if (s.delivered > 1)
    o << ", " << fmt("%.3f", s.rateHz()) << " Hz over " << fmt("%.3f", s.spanSeconds()) << " s ("
      << fmt("%.6f", s.first_s) << " .. " << fmt("%.6f", s.last_s) << ")";
  else if (s.delivered == 1)
    o << ", at " << fmt("%.6f", s.first_s);
  o << "\n  largest gap " << fmt("%.3f", s.largest_gap_s) << " s";
  if (s.largest_gap_s > 0) o << " (ending at " << fmt("%.6f", s.largest_gap_at_s) << ")";
  o << "; stamps: " << s.negative << " negative, " << s.zero << " zero, " << s.non_increasing
    << " non-increasing, " << s.gaps << " gaps; " << s.dropped_stamp << " dropped, " << s.repaired_stamp
    << " repaired, " << s.dropped_late << " late";
  if (s.disabled) o << ", " << s.disabled << " disabled";
  o << "\n";
  if (hasPoints(s) && s.delivered > 0) {
    o << "  " << (s.kind == SensorKind::Scan2D ? "rays" : "points") << " " << s.min_points << ".."
      << s.max_points << " (mean " << fmt("%.1f", s.meanPoints()) << ")";
    if (s.kind == SensorKind::Scan2D)
      o << ", fov " << fmt("%.2f", s.fov_deg) << " deg (rays x " << fmt("%.3f", s.resolution_deg)
        << " deg; first to last ray " << fmt("%.2f", s.aperture_deg) << ", " << (s.right_to_left ? "CCW" : "CW")
        << "), max range " << fmt("%.2f", s.max_range_m) << " m, " << fmt("%.1f", 100 * s.validRayFraction())
        << " % of rays valid";
    if (s.invalid_values) o << ", " << s.invalid_values << " NaN/inf filtered";
    o << "\n";
  }
  const PoseXyzYpr p = toXyzYpr(s.T_base_sensor);
  o << "  sensor pose x " << fmt("%.3f", p.x_m) << " y " << fmt("%.3f", p.y_m) << " z " << fmt("%.3f", p.z_m)
    << " m, yaw " << fmt("%.3f", p.yaw_deg) << " pitch " << fmt("%.3f", p.pitch_deg) << " roll "
    << fmt("%.3f", p.roll_deg) << " deg (" << (s.pose_from_ini ? "ini" : "log") << ")\n";
}

common::Json labelJson(const LabelStats& s) {
  common::Json j = common::Json::object();
  j["label"] = s.label;
  j["kind"] = sensorKindName(s.kind);
  j["class"] = s.obs_class;
  j["read"] = s.read;
  j["delivered"] = s.delivered;
  j["rate_hz"] = s.rateHz();
  j["first_stamp_s"] = s.first_s;
  j["last_stamp_s"] = s.last_s;
  j["span_s"] = s.spanSeconds();
  j["largest_gap_s"] = s.largest_gap_s;
  j["largest_gap_end_s"] = s.largest_gap_at_s;
  common::Json& st = j["stamps"] = common::Json::object();
  st["negative"] = s.negative;
  st["zero"] = s.zero;
  st["non_increasing"] = s.non_increasing;
  st["gaps"] = s.gaps;
  st["dropped"] = s.dropped_stamp;
  st["repaired"] = s.repaired_stamp;
  st["late"] = s.dropped_late;
  st["disabled"] = s.disabled;
  if (hasPoints(s) && s.delivered > 0) {
    j["min_points"] = s.min_points;
    j["max_points"] = s.max_points;
    j["mean_points"] = s.meanPoints();
    j["invalid_values_filtered"] = s.invalid_values;
  }
  if (s.kind == SensorKind::Scan2D && s.delivered > 0) {
    j["fov_deg"] = s.fov_deg;
    j["aperture_deg"] = s.aperture_deg;
    j["resolution_deg"] = s.resolution_deg;
    j["max_range_m"] = s.max_range_m;
    j["right_to_left"] = s.right_to_left;
    j["valid_ray_fraction"] = s.validRayFraction();
  }
  const PoseXyzYpr p = toXyzYpr(s.T_base_sensor);
  common::Json& T = j["T_base_sensor"] = common::Json::object();
  T["x_m"] = p.x_m;
  T["y_m"] = p.y_m;
  T["z_m"] = p.z_m;
  T["yaw_deg"] = p.yaw_deg;
  T["pitch_deg"] = p.pitch_deg;
  T["roll_deg"] = p.roll_deg;
  T["source"] = s.pose_from_ini ? "ini" : "log";
  return j;
}

void issuesJson(common::Json& j, const StreamReport& r) {
  j["stamp_issue_count"] = r.issue_count;
  common::Json& a = j["stamp_issues"] = common::Json::array();
  for (const auto& i : r.issues) {
    common::Json e = common::Json::object();
    e["type"] = stampIssueName(i.type);
    e["label"] = i.label;
    e["record"] = i.record;
    e["stamp_s"] = i.stamp_s;
    e["previous_s"] = i.previous_s;
    e["action"] = i.action;
    a.push(std::move(e));
  }
}

std::map<std::string, std::size_t> deliveredByKind(const StreamReport& r) {
  std::map<std::string, std::size_t> n;
  for (const auto& s : r.labels) n[sensorKindName(s.kind)] += s.delivered;
  return n;
}

}  // namespace

PoseXyzYpr toXyzYpr(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.linear();
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  const double pitch = std::asin(std::max(-1.0, std::min(1.0, -R(2, 0))));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const Eigen::Vector3d t = T.translation();
  return {t.x(), t.y(), t.z(), yaw / kDeg, pitch / kDeg, roll / kDeg};
}

std::string reportToText(const StreamReport& r) {
  std::ostringstream o;
  o << r.file << ": " << r.format << ", " << r.records << " records, " << r.delivered()
    << " measurements delivered, " << (r.complete ? "complete" : "STOPPED: " + r.stop_reason) << "\n\n";
  for (const auto& s : r.labels) labelText(o, s);
  o << "\ntotals:";
  for (const auto& [kind, n] : deliveredByKind(r)) o << " " << kind << " " << n;
  o << "\n";
  if (!r.other_classes.empty()) {
    o << "\nother classes (counted, delivered as kind 'other' when observations):";
    for (const auto& [c, n] : r.other_classes) o << " " << c << " x" << n;
    o << "\n";
  }
  if (!r.unknown_lines.empty()) {
    o << "\nunknown CARMEN lines (counted):";
    for (const auto& [t, n] : r.unknown_lines) o << " " << t << " x" << n;
    o << "\n";
  }
  if (r.malformed_lines_skipped) o << "malformed lines skipped: " << r.malformed_lines_skipped << "\n";
  if (r.inferred_action_stamps)
    o << "odometry actions without stamp (stamped like their sensory frame): " << r.inferred_action_stamps << "\n";
  if (r.imu.queries)
    o << "lidar-IMU association: " << r.imu.bracketed << " of " << r.imu.queries << " bracketed ("
      << r.imu.missing_before << " without IMU before, " << r.imu.missing_after << " without IMU after)\n";
  for (const auto& c : checkImuRates(r))
    if (!c.ok) o << "WARNING: " << c.message << "\n";
  o << "\nstamp issues: " << r.issue_count << "\n";
  for (std::size_t i = 0; i < r.issues.size() && i < kTextIssues; ++i) {
    const auto& is = r.issues[i];
    o << "  record " << is.record << " " << is.label << ": " << stampIssueName(is.type) << " "
      << fmt("%.6f", is.stamp_s) << " after " << fmt("%.6f", is.previous_s) << " (" << is.action << ")\n";
  }
  if (r.issue_count > kTextIssues) o << "  ... (" << r.issue_count - kTextIssues << " more; see --json)\n";
  return o.str();
}

std::string reportToJson(const StreamReport& r) {
  common::Json j = common::Json::object();
  j["file"] = r.file;
  j["format"] = r.format;
  j["records"] = r.records;
  j["delivered"] = r.delivered();
  j["complete"] = r.complete;
  j["stop_reason"] = r.stop_reason;
  common::Json& by_kind = j["delivered_by_kind"] = common::Json::object();
  for (const auto& [kind, n] : deliveredByKind(r)) by_kind[kind] = n;
  common::Json& sensors = j["sensors"] = common::Json::array();
  for (const auto& s : r.labels) sensors.push(labelJson(s));
  common::Json& other = j["other_classes"] = common::Json::object();
  for (const auto& [c, n] : r.other_classes) other[c] = n;
  common::Json& unknown = j["unknown_carmen_lines"] = common::Json::object();
  for (const auto& [t, n] : r.unknown_lines) unknown[t] = n;
  j["malformed_lines_skipped"] = r.malformed_lines_skipped;
  j["inferred_action_stamps"] = r.inferred_action_stamps;
  common::Json& imu = j["imu_association"] = common::Json::object();
  imu["queries"] = r.imu.queries;
  imu["bracketed"] = r.imu.bracketed;
  imu["missing_before"] = r.imu.missing_before;
  imu["missing_after"] = r.imu.missing_after;
  common::Json& checks = j["imu_rate_checks"] = common::Json::array();
  for (const auto& c : checkImuRates(r)) {
    common::Json e = common::Json::object();
    e["imu"] = c.imu_label;
    e["lidar"] = c.lidar_label;
    e["imu_hz"] = c.imu_hz;
    e["lidar_hz"] = c.lidar_hz;
    e["ok"] = c.ok;
    e["message"] = c.message;
    checks.push(std::move(e));
  }
  issuesJson(j, r);
  return j.dump() + "\n";
}

}  // namespace slamnav::io
