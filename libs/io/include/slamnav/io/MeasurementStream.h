// One time-ordered stream of typed measurements from any supported log:
// MRPT rawlogs (both formats, plain or gzip) and CARMEN logs (plain or gzip).
// Streams record by record (never loads the whole file), applies per-sensor
// INI overrides and time checks, restores time order within a bounded window,
// and counts everything in report().
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "slamnav/io/IngestParams.h"
#include "slamnav/io/Measurement.h"
#include "slamnav/io/StreamReport.h"

namespace slamnav::io {

class RecordSource;

/// The IMU samples around a stamp, each within the tolerance (or absent).
struct ImuBracket {
  std::optional<Measurement> before;  ///< last IMU sample at or before the stamp
  std::optional<Measurement> after;   ///< first IMU sample at or after the stamp
  bool complete() const { return before.has_value() && after.has_value(); }
};

class MeasurementStream {
 public:
  /// Opens `path`; throws InputError naming it when missing or unreadable.
  MeasurementStream(const std::string& path, const IngestParams& params);
  /// Runs over any source (e.g. live sensors); `name` stands for the file in
  /// the report and in errors.
  MeasurementStream(std::unique_ptr<RecordSource> source, const IngestParams& params, const std::string& name);
  ~MeasurementStream();
  MeasurementStream(MeasurementStream&&) noexcept;
  MeasurementStream& operator=(MeasurementStream&&) noexcept;

  /// The next measurement in time order; nullopt at the end. At a truncated or
  /// corrupt record it first delivers everything read before it, then throws
  /// TruncatedInputError (rawlog) or InputError (malformed CARMEN line).
  std::optional<Measurement> next();

  /// Like next(), but returns nullopt as soon as the source had nothing within
  /// its own timeout (a live source), with nothing due; ended() tells the end.
  /// A measurement leaves once the source's newest stamp is reorder_window_s
  /// past it: that window is the latency added by time ordering.
  std::optional<Measurement> poll();
  /// The source ended and everything was delivered (poll() gives no more).
  bool ended() const;

  /// The IMU samples bracketing `stamp_s` within [input] imu_tolerance_s, from
  /// the ones already delivered and those still held (reads ahead as needed).
  /// Counted in report().imu.
  ImuBracket imuBracket(double stamp_s);

  const StreamReport& report() const;
  /// Fraction of the file consumed, in [0, 1] (compressed bytes for gzip).
  double fractionRead() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slamnav::io
