#include "slamnav/io/LogConverter.h"

#include <mrpt/obs/CObservationOdometry.h>

#include <algorithm>
#include <cstdlib>

#include "slamnav/common/Error.h"
#include "slamnav/io/MeasurementStream.h"
#include "slamnav/io/RawlogWriter.h"

namespace slamnav::io {

TimeBound parseTimeBound(const std::string& text, const std::string& what) {
  TimeBound b;
  std::string s = text;
  if (!s.empty() && s[0] == '+') {
    b.relative = true;
    s = s.substr(1);
  }
  char* end = nullptr;
  b.seconds = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size())
    throw common::UsageError(what + " expects seconds (absolute, or +S from the first stamp), got '" + text + "'");
  return b;
}

namespace {
double resolve(const TimeBound& b, double first_s) { return b.relative ? first_s + b.seconds : b.seconds; }

/// Odometry observation carrying a scan's odometry pose, stamped like the scan.
mrpt::obs::CObservationOdometry scanOdometry(const Measurement& m) {
  mrpt::obs::CObservationOdometry o;
  o.sensorLabel = m.label + "_ODOM";
  o.timestamp = m.obs->timestamp;
  o.odometry = mrpt::poses::CPose2D(m.odometry->x, m.odometry->y, m.odometry->yaw);
  return o;
}

bool wanted(const ConvertOptions& o, const std::string& label) {
  return o.labels.empty() || std::find(o.labels.begin(), o.labels.end(), label) != o.labels.end();
}

/// The filtered copy; `result` accumulates the per-label counts (kept when the input fails midway).
void copyMeasurements(MeasurementStream& stream, RawlogWriter& writer, const ConvertOptions& options,
                      const ConvertProgress& progress, ConvertResult& result) {
  std::optional<double> first_s;
  std::size_t items = 0;
  while (auto m = stream.next()) {
    if (!first_s) first_s = m->stamp_s;
    if (progress && (++items % 256) == 0) progress(stream.fractionRead(), items);
    if (!wanted(options, m->label)) continue;
    if (options.from && m->stamp_s < resolve(*options.from, *first_s)) continue;
    if (options.to && m->stamp_s > resolve(*options.to, *first_s)) break;
    const bool is_odometry = m->kind == SensorKind::WheelOdometry;
    if (options.scan_odometry && m->odometry && !is_odometry) {
      writer.write(scanOdometry(*m));
      result.written_per_label[m->label + "_ODOM"]++;
    }
    writer.write(*m->obs);
    result.written_per_label[m->label]++;
  }
}
}  // namespace

ConvertResult convertLog(const std::string& in, const std::string& out, const IngestParams& params,
                         const ConvertOptions& options, const ConvertProgress& progress) {
  MeasurementStream stream(in, params);
  RawlogWriter writer(out);
  ConvertResult result;
  try {
    copyMeasurements(stream, writer, options, progress, result);
  } catch (const common::InputError& e) {
    if (!options.salvage) throw;
    result.input_error = e.what();
  }
  writer.commit();
  result.written = writer.written();
  result.report = stream.report();
  return result;
}

}  // namespace slamnav::io
