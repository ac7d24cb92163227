// Everything a MeasurementStream counted: per-sensor statistics, stamp
// problems with their records, classes it does not deliver, skipped lines and
// lidar-IMU associations. Filled while streaming; complete at end of input.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "slamnav/io/Measurement.h"
#include "slamnav/io/StampChecker.h"

namespace slamnav::io {

struct LabelStats {
  std::string label;
  SensorKind kind = SensorKind::Other;
  std::string obs_class;              ///< MRPT class of the delivered observations
  std::size_t read = 0;               ///< measurements read from the file
  std::size_t delivered = 0;          ///< passed every check and left the stream
  std::size_t dropped_stamp = 0;      ///< dropped for a negative/zero/non-increasing stamp
  std::size_t repaired_stamp = 0;
  std::size_t dropped_late = 0;       ///< arrived later than the reorder window
  std::size_t disabled = 0;           ///< dropped by [sensor.LABEL] enabled = false
  std::size_t negative = 0, zero = 0, non_increasing = 0, gaps = 0;
  double first_s = std::numeric_limits<double>::quiet_NaN();
  double last_s = std::numeric_limits<double>::quiet_NaN();
  double largest_gap_s = 0;           ///< between delivered stamps
  double largest_gap_at_s = 0;        ///< stamp that ended the largest gap
  // Scans and clouds
  std::size_t min_points = std::numeric_limits<std::size_t>::max(), max_points = 0;
  double sum_points = 0;              ///< rays (2D) or points (3D), for the mean
  double sum_valid_rays = 0;          ///< 2D: rays marked valid (a return within range)
  std::size_t invalid_values = 0;     ///< NaN/inf ranges (2D) filtered as invalid
  double aperture_deg = 0;            ///< 2D: first to last ray (MRPT aperture)
  double resolution_deg = 0;          ///< 2D: beam spacing
  double fov_deg = 0;                 ///< 2D: rays × spacing (the sector the beams cover)
  double max_range_m = 0;             ///< 2D: sensor max range
  bool right_to_left = true;
  Eigen::Isometry3d T_base_sensor = Eigen::Isometry3d::Identity();  ///< of the last delivered
  bool pose_from_ini = false;

  double spanSeconds() const { return delivered > 1 ? last_s - first_s : 0.0; }
  double rateHz() const { return spanSeconds() > 0 ? (delivered - 1) / spanSeconds() : 0.0; }
  double meanPoints() const { return delivered > 0 ? sum_points / delivered : 0.0; }
  double validRayFraction() const { return sum_points > 0 ? sum_valid_rays / sum_points : 0.0; }
};

struct ImuAssociationStats {
  std::size_t queries = 0;         ///< scans/clouds asked for
  std::size_t bracketed = 0;       ///< an IMU sample within tolerance on both sides
  std::size_t missing_before = 0;  ///< no IMU sample within tolerance before
  std::size_t missing_after = 0;   ///< no IMU sample within tolerance after
};

struct StreamReport {
  static constexpr std::size_t kMaxListedIssues = 200;

  std::string file;
  std::string format;          ///< "rawlog (observations)", "rawlog (actions/sensory frames)", "carmen"
  std::size_t records = 0;     ///< rawlog objects or CARMEN lines read
  std::vector<LabelStats> labels;                  ///< in order of first appearance
  std::map<std::string, std::size_t> other_classes;  ///< MRPT classes counted, not delivered
  std::map<std::string, std::size_t> unknown_lines;  ///< CARMEN line types counted, not delivered
  std::size_t malformed_lines_skipped = 0;
  std::vector<std::size_t> malformed_line_numbers;  ///< first kMaxListedIssues
  std::size_t inferred_action_stamps = 0;  ///< CActionRobotMovement2D without stamp: took its frame's
  std::size_t issue_count = 0;             ///< all stamp issues (gaps, late included)
  std::vector<StampIssue> issues;          ///< the first kMaxListedIssues of them
  ImuAssociationStats imu;
  bool complete = false;       ///< the stream reached the end of the file
  std::string stop_reason;     ///< "end of file" or the error that stopped it

  LabelStats* find(const std::string& label);
  const LabelStats* find(const std::string& label) const;
  LabelStats& labelStats(const std::string& label, SensorKind kind);
  void addIssue(const StampIssue& issue);
  std::size_t delivered() const;
};

}  // namespace slamnav::io
