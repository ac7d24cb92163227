// Internal: a reader of one log format that turns each record into
// measurements (stamps as read, before checks), counting what it skips.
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
  /// The measurements of the next record (possibly none); nullopt at end of file.
  /// Counts other classes / unknown lines into `report`. Throws InputError.
  virtual std::optional<std::vector<SourceMeasurement>> read(StreamReport& report) = 0;
  virtual double fractionRead() const = 0;
  virtual std::string formatName() const = 0;
};

std::unique_ptr<RecordSource> openRawlogSource(const std::string& path);
std::unique_ptr<RecordSource> openCarmenSource(const std::string& path, const CarmenParams& params);

/// "rawlog" or "carmen" for `path`, from [input] format, the extension and the content.
std::string detectFormat(const std::string& path, const std::string& format_param);

}  // namespace slamnav::io
