// Log conversion: any input MeasurementStream reads (CARMEN, rawlog) into an
// observations-only MRPT rawlog, optionally cut to a time range and a set of
// sensor labels, so that MRPT's own tools can replay it.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "slamnav/io/IngestParams.h"
#include "slamnav/io/StreamReport.h"

namespace slamnav::io {

/// A time bound: absolute seconds, or relative to the first stamp of the log.
struct TimeBound {
  double seconds = 0;
  bool relative = false;
};

/// "+12.5" is relative, "976052870.1" absolute; throws UsageError when malformed.
TimeBound parseTimeBound(const std::string& text, const std::string& what);

struct ConvertOptions {
  std::optional<TimeBound> from, to;
  std::vector<std::string> labels;  ///< empty = all
  /// Write a scan's odometry pose (CARMEN FLASER odom_x/y/theta) as a
  /// CObservationOdometry labelled "<LABEL>_ODOM" with the scan's stamp, just
  /// before the scan, so MRPT tools see odometry even in logs without ODOM lines.
  bool scan_odometry = true;
  /// On a truncated/corrupt input record, keep (commit) what was converted
  /// before it instead of leaving no output; the error is in ConvertResult.
  bool salvage = false;
};

struct ConvertResult {
  std::size_t written = 0;
  std::map<std::string, std::size_t> written_per_label;
  StreamReport report;  ///< of the input stream
  std::string input_error;  ///< salvage only: the error that stopped the input early
};

/// Progress callback: fraction of the input read, measurements read.
using ConvertProgress = std::function<void(double fraction, std::size_t items)>;

/// Convert `in` to `out` (written atomically; gzip when `out` ends in ".gz").
/// A truncated input stops with its error and leaves no output file, unless
/// options.salvage (then the records before the bad one are written).
ConvertResult convertLog(const std::string& in, const std::string& out, const IngestParams& params,
                         const ConvertOptions& options, const ConvertProgress& progress = {});

}  // namespace slamnav::io
