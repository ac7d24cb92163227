// A reader of records that turns each one into measurements (stamps as read,
// before checks), counting what it skips. The log readers (rawlog, CARMEN)
// implement it, and so does the live sensor set (libs/live): MeasurementStream
// runs over any of them, so replay and live share one path.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "slamnav/io/IngestParams.h"
#include "slamnav/io/Measurement.h"
#include "slamnav/io/StreamReport.h"

namespace slamnav::io {

/// A measurement as it comes out of a source, with the NaN/inf values it filtered.
struct SourceMeasurement {
  Measurement m;
  std::size_t invalid_values = 0;
};

class RecordSource {
 public:
  virtual ~RecordSource() = default;
  /// The measurements of the next record (possibly none); nullopt at the end.
  /// Counts other classes / unknown lines into `report`. Throws InputError.
  /// A live source returns an empty record when nothing arrived within its
  /// timeout (MeasurementStream::poll() then returns to its caller).
  virtual std::optional<std::vector<SourceMeasurement>> read(StreamReport& report) = 0;
  virtual double fractionRead() const = 0;
  virtual std::string formatName() const = 0;
};

std::unique_ptr<RecordSource> openRawlogSource(const std::string& path);
std::unique_ptr<RecordSource> openCarmenSource(const std::string& path, const CarmenParams& params);
/// The reader for `path` by detectFormat(); throws InputError naming it.
std::unique_ptr<RecordSource> openLogSource(const std::string& path, const IngestParams& params);

/// "rawlog" or "carmen" for `path`, from [input] format, the extension and the content.
std::string detectFormat(const std::string& path, const std::string& format_param);

/// An MRPT observation as a measurement (kind, label, stamp, sensor pose,
/// odometry; NaN/inf ranges of 2D scans filtered), the same adapter the log
/// readers use. `record` is the caller's record index.
SourceMeasurement measurementFromObservation(const std::shared_ptr<mrpt::obs::CObservation>& obs,
                                             std::size_t record);

}  // namespace slamnav::io
