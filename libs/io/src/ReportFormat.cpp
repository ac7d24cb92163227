#include "slamnav/io/ReportFormat.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "JsonWriter.h"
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

void labelJson(JsonWriter& j, const LabelStats& s) {
  j.beginObject();
  j.value("label", s.label).value("kind", sensorKindName(s.kind)).value("class", s.obs_class);
  j.value("read", s.read).value("delivered", s.delivered).value("rate_hz", s.rateHz());
  j.value("first_stamp_s", s.first_s).value("last_stamp_s", s.last_s).value("span_s", s.spanSeconds());
  j.value("largest_gap_s", s.largest_gap_s).value("largest_gap_end_s", s.largest_gap_at_s);
  j.beginObject("stamps").value("negative", s.negative).value("zero", s.zero);
  j.value("non_increasing", s.non_increasing).value("gaps", s.gaps).value("dropped", s.dropped_stamp);
  j.value("repaired", s.repaired_stamp).value("late", s.dropped_late).value("disabled", s.disabled).endObject();
  if (hasPoints(s) && s.delivered > 0) {
    j.value("min_points", s.min_points).value("max_points", s.max_points).value("mean_points", s.meanPoints());
    j.value("invalid_values_filtered", s.invalid_values);
  }
  if (s.kind == SensorKind::Scan2D && s.delivered > 0) {
    j.value("fov_deg", s.fov_deg).value("aperture_deg", s.aperture_deg).value("resolution_deg", s.resolution_deg);
    j.value("max_range_m", s.max_range_m).value("right_to_left", s.right_to_left);
    j.value("valid_ray_fraction", s.validRayFraction());
  }
  const PoseXyzYpr p = toXyzYpr(s.T_base_sensor);
  j.beginObject("T_base_sensor").value("x_m", p.x_m).value("y_m", p.y_m).value("z_m", p.z_m);
  j.value("yaw_deg", p.yaw_deg).value("pitch_deg", p.pitch_deg).value("roll_deg", p.roll_deg);
  j.value("source", s.pose_from_ini ? "ini" : "log").endObject();
  j.endObject();
}

void issuesJson(JsonWriter& j, const StreamReport& r) {
  j.value("stamp_issue_count", r.issue_count);
  j.beginArray("stamp_issues");
  for (const auto& i : r.issues) {
    j.beginObject().value("type", stampIssueName(i.type)).value("label", i.label).value("record", i.record);
    j.value("stamp_s", i.stamp_s).value("previous_s", i.previous_s).value("action", i.action).endObject();
  }
  j.endArray();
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
  JsonWriter j;
  j.beginObject().value("file", r.file).value("format", r.format).value("records", r.records);
  j.value("delivered", r.delivered()).value("complete", r.complete).value("stop_reason", r.stop_reason);
  j.beginObject("delivered_by_kind");
  for (const auto& [kind, n] : deliveredByKind(r)) j.value(kind.c_str(), n);
  j.endObject().beginArray("sensors");
  for (const auto& s : r.labels) labelJson(j, s);
  j.endArray();
  j.beginObject("other_classes");
  for (const auto& [c, n] : r.other_classes) j.value(c.c_str(), n);
  j.endObject().beginObject("unknown_carmen_lines");
  for (const auto& [t, n] : r.unknown_lines) j.value(t.c_str(), n);
  j.endObject().value("malformed_lines_skipped", r.malformed_lines_skipped);
  j.value("inferred_action_stamps", r.inferred_action_stamps);
  j.beginObject("imu_association").value("queries", r.imu.queries).value("bracketed", r.imu.bracketed);
  j.value("missing_before", r.imu.missing_before).value("missing_after", r.imu.missing_after).endObject();
  j.beginArray("imu_rate_checks");
  for (const auto& c : checkImuRates(r)) {
    j.beginObject().value("imu", c.imu_label).value("lidar", c.lidar_label).value("imu_hz", c.imu_hz);
    j.value("lidar_hz", c.lidar_hz).value("ok", c.ok).value("message", c.message).endObject();
  }
  j.endArray();
  issuesJson(j, r);
  j.endObject();
  return j.str() + "\n";
}

}  // namespace slamnav::io
