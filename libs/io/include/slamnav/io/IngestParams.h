// Ingestion parameters: [input] (format, reorder window, default time checks),
// [carmen] (how CARMEN lines become scans) and one optional [sensor.LABEL] per
// sensor (pose override, time policy, time offset). Shipped defaults: ini/ingest.ini.
#pragma once

#include <map>
#include <string>

#include "slamnav/config/Field.h"

namespace slamnav::config {
class Loader;
}

namespace slamnav::io {

/// [input]
struct InputParams {
  std::string format = "auto";
  double reorder_window_s = 1.0;
  std::string stamp_policy = "drop";
  double max_gap_s = 1.0;
  double imu_tolerance_s = 0.05;

  template <class V>
  void visit(V& v) {
    v.field("format", format, "auto (by extension, then content) | rawlog | carmen",
            config::Choices{{"auto", "rawlog", "carmen"}});
    v.field("reorder_window_s", reorder_window_s,
            "measurements are held this long to restore time order (Intel's CARMEN log is up to 0.9 s out "
            "of order); anything arriving later than that is dropped and reported as late",
            config::nonNegative());
    v.field("stamp_policy", stamp_policy,
            "default for every sensor: what to do with a negative, zero or (after time ordering) "
            "non-increasing stamp: drop | keep | repair (= previous stamp + the sensor's typical period)",
            config::Choices{{"drop", "keep", "repair"}});
    v.field("max_gap_s", max_gap_s, "default for every sensor: a larger gap between stamps is reported",
            config::positive());
    v.field("imu_tolerance_s", imu_tolerance_s,
            "lidar-IMU association: an IMU sample bracketing a scan must lie within this time of it",
            config::positive());
  }
  void validate() const {}
};

/// [carmen]
struct CarmenParams {
  double start_angle_deg = -90.0;
  double resolution_deg = 0.0;
  double max_range_m = 0.0;
  double min_range_m = 0.0;
  std::string malformed_lines = "fail";

  template <class V>
  void visit(V& v) {
    v.field("start_angle_deg", start_angle_deg,
            "angle of the first FLASER/RLASER beam (CARMEN: -90, counter-clockwise)",
            config::between(-180, 180));
    v.field("resolution_deg", resolution_deg,
            "beam spacing; 0 = PARAM laser_*_resolution if present, else CARMEN's guess from the beam "
            "count (180/181: 1, 360/361: 0.5, 400/401: 0.25, otherwise 180/(n-1))",
            config::between(0, 10));
    v.field("max_range_m", max_range_m,
            "readings at or beyond are no-returns (invalid); 0 = PARAM robot_front_laser_max if present, "
            "else 80 (CARMEN's default)",
            config::nonNegative());
    v.field("min_range_m", min_range_m, "readings at or below are invalid", config::nonNegative());
    v.field("malformed_lines", malformed_lines,
            "a FLASER/RLASER/ROBOTLASER1/RAWLASERn/ODOM/IMU/PARAM line that does not parse: fail "
            "(InputError naming file and line) | skip "
            "(counted and reported)",
            config::Choices{{"fail", "skip"}});
  }
  void validate() const;
};

/// [sensor.LABEL]; defaults for stamp_policy and max_gap_s come from [input].
struct SensorParams {
  bool enabled = true;
  std::string pose_source = "log";
  double x_m = 0, y_m = 0, z_m = 0, yaw_deg = 0, pitch_deg = 0, roll_deg = 0;
  std::string stamp_policy = "drop";
  double max_gap_s = 1.0;
  double time_offset_s = 0.0;

  template <class V>
  void visit(V& v) {
    v.field("enabled", enabled, "false drops every measurement of this sensor");
    v.field("pose_source", pose_source,
            "log = sensor pose from the observation (CARMEN: PARAM robot_*laser_offset); ini = the "
            "x_m..roll_deg below",
            config::Choices{{"log", "ini"}});
    v.field("x_m", x_m, "sensor position on the base, forward (pose_source = ini)");
    v.field("y_m", y_m, "sensor position on the base, left (pose_source = ini)");
    v.field("z_m", z_m, "sensor position on the base, up (pose_source = ini)");
    v.field("yaw_deg", yaw_deg, "sensor orientation on the base, about z (pose_source = ini)",
            config::between(-360, 360));
    v.field("pitch_deg", pitch_deg, "about the new y, after yaw (pose_source = ini)", config::between(-360, 360));
    v.field("roll_deg", roll_deg, "about the new x, after pitch (pose_source = ini)", config::between(-360, 360));
    v.field("stamp_policy", stamp_policy, "drop | keep | repair (see [input])",
            config::Choices{{"drop", "keep", "repair"}});
    v.field("max_gap_s", max_gap_s, "a larger gap between this sensor's stamps is reported", config::positive());
    v.field("time_offset_s", time_offset_s, "added to every stamp of this sensor (latency correction)");
  }
  void validate() const {}
};

struct IngestParams {
  InputParams input;
  CarmenParams carmen;
  std::map<std::string, SensorParams> sensors;  ///< by label, only those configured

  /// The parameters of `label`: its [sensor.LABEL] section, or the [input] defaults.
  SensorParams forLabel(const std::string& label) const;
};

/// Read [input], [carmen] and every [sensor.*] section strictly.
IngestParams loadIngestParams(config::Loader& loader);

}  // namespace slamnav::io
