// The stream's algorithm, per record read:
//   1. the source turns it into measurements (stamps as in the file);
//   2. per sensor: [sensor.LABEL] enabled, pose override and time offset;
//   3. per sensor: negative / zero stamps, with the sensor's policy;
//   4. into the reorder buffer, unless older than what already left (late);
// a measurement leaves the buffer once it holds reorder_window_s beyond it, then
//   5. per sensor, in time order: non-increasing stamps (policy) and gaps.
// Real logs need step 4 even for one sensor: Intel's CARMEN log has FLASER lines
// up to 0.9 s out of order. A source error is held back until everything read
// before it has left.
#include "slamnav/io/MeasurementStream.h"

#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose3D.h>

#include <cmath>
#include <deque>
#include <exception>
#include <map>

#include "ObservationAdapter.h"
#include "RecordSource.h"
#include "slamnav/common/Error.h"
#include "slamnav/io/ReorderBuffer.h"

namespace slamnav::io {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::Isometry3d iniPose(const SensorParams& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(p.x_m, p.y_m, p.z_m);
  T.linear() = (Eigen::AngleAxisd(p.yaw_deg * kDeg, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(p.pitch_deg * kDeg, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(p.roll_deg * kDeg, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

struct SensorState {
  SensorParams params;
  StampChecker checker;
};

void countProblem(LabelStats& s, StampIssueType t) {
  if (t == StampIssueType::Negative) ++s.negative;
  if (t == StampIssueType::Zero) ++s.zero;
  if (t == StampIssueType::NonIncreasing) ++s.non_increasing;
}

void scanStats(LabelStats& s, const mrpt::obs::CObservation& obs) {
  const auto* scan = dynamic_cast<const mrpt::obs::CObservation2DRangeScan*>(&obs);
  if (!scan) return;
  const std::size_t n = scan->getScanSize();
  s.aperture_deg = scan->aperture / kDeg;
  s.resolution_deg = n > 1 ? s.aperture_deg / static_cast<double>(n - 1) : 0.0;
  s.fov_deg = s.resolution_deg * static_cast<double>(n);
  s.max_range_m = scan->maxRange;
  s.right_to_left = scan->rightToLeft;
  for (std::size_t i = 0; i < n; ++i) s.sum_valid_rays += scan->getScanRangeValidity(i) ? 1 : 0;
}

}  // namespace

struct MeasurementStream::Impl {
  std::string path;
  IngestParams params;
  std::unique_ptr<RecordSource> source;
  StreamReport report;
  std::map<std::string, SensorState> sensors;
  ReorderBuffer<Measurement> buffer;
  std::deque<Measurement> imu_history;
  bool source_done = false;
  std::exception_ptr pending_error;

  Impl(const std::string& p, const IngestParams& ip) : path(p), params(ip), buffer(ip.input.reorder_window_s) {
    report.file = p;
    const std::string format = detectFormat(p, ip.input.format);
    source = format == "carmen" ? openCarmenSource(p, ip.carmen) : openRawlogSource(p);
    report.format = format;
  }
  Impl(std::unique_ptr<RecordSource> s, const IngestParams& ip, const std::string& name)
      : path(name), params(ip), source(std::move(s)), buffer(ip.input.reorder_window_s) {
    report.file = name;
    report.format = source->formatName();
  }

  SensorState& sensor(const std::string& label) {
    auto it = sensors.find(label);
    if (it != sensors.end()) return it->second;
    const SensorParams sp = params.forLabel(label);
    return sensors.emplace(label, SensorState{sp, StampChecker(label, parseStampPolicy(sp.stamp_policy), sp.max_gap_s)})
        .first->second;
  }

  void intake(SourceMeasurement&& sm) {
    Measurement& m = sm.m;
    SensorState& st = sensor(m.label);
    LabelStats& stats = report.labelStats(m.label, m.kind);
    ++stats.read;
    stats.obs_class = m.obs->GetRuntimeClass()->className;
    if (!st.params.enabled) {
      ++stats.disabled;
      return;
    }
    if (m.kind == SensorKind::Other) report.other_classes[m.obs->GetRuntimeClass()->className]++;
    if (st.params.pose_source == "ini") {
      m.T_base_sensor = iniPose(st.params);
      m.obs->setSensorPose(toCPose3D(m.T_base_sensor));
      stats.pose_from_ini = true;
    }
    if (!applyVerdict(st.checker.checkValue(m.stamp_s + st.params.time_offset_s, m.record), m, stats)) return;
    if (buffer.isLate(m.stamp_s)) {
      report.addIssue(StampIssue{StampIssueType::Late, m.label, m.record, m.stamp_s, 0.0, "dropped"});
      ++stats.dropped_late;
      return;
    }
    stats.invalid_values += sm.invalid_values;
    buffer.push(m.stamp_s, std::move(m));
  }

  /// Count the verdict's issues; false when the measurement is dropped.
  bool applyVerdict(const StampVerdict& v, Measurement& m, LabelStats& stats) {
    if (v.problem) {
      report.addIssue(*v.problem);
      countProblem(stats, v.problem->type);
    }
    if (v.gap) {
      report.addIssue(*v.gap);
      ++stats.gaps;
    }
    if (!v.keep) {
      ++stats.dropped_stamp;
      return false;
    }
    if (v.problem && v.problem->action == "repaired") ++stats.repaired_stamp;
    if (v.stamp_s != m.stamp_s) {
      m.stamp_s = v.stamp_s;
      m.obs->timestamp = mrpt::Clock::fromDouble(v.stamp_s);
    }
    return true;
  }

  enum class Read { Some, Nothing, Done };

  bool readMore() { return readRecord() != Read::Done; }

  /// Nothing: the record was empty (a live source's timeout, or a record without measurements).
  Read readRecord() {
    if (source_done) return Read::Done;
    try {
      auto record = source->read(report);
      if (!record) {
        stop("end of file", true);
        return Read::Done;
      }
      for (auto& sm : *record) intake(std::move(sm));
      return record->empty() ? Read::Nothing : Read::Some;
    } catch (const common::Error& e) {
      pending_error = std::current_exception();
      stop(e.what(), false);
    } catch (const std::exception& e) {
      pending_error = std::make_exception_ptr(common::InputError(path, report.records, e.what()));
      stop(e.what(), false);
    }
    return Read::Done;
  }

  void stop(const std::string& reason, bool complete) {
    source_done = true;
    report.complete = complete;
    report.stop_reason = reason;
    report.format = source->formatName();
  }

  Measurement deliver(Measurement m) {
    LabelStats& s = report.labelStats(m.label, m.kind);
    if (s.delivered > 0 && m.stamp_s - s.last_s > s.largest_gap_s) {
      s.largest_gap_s = m.stamp_s - s.last_s;
      s.largest_gap_at_s = m.stamp_s;
    }
    if (s.delivered == 0) s.first_s = m.stamp_s;
    s.last_s = m.stamp_s;
    ++s.delivered;
    s.T_base_sensor = m.T_base_sensor;
    if (m.kind == SensorKind::Scan2D || m.kind == SensorKind::Cloud3D) {
      const std::size_t n = pointCount(*m.obs);
      s.min_points = std::min(s.min_points, n);
      s.max_points = std::max(s.max_points, n);
      s.sum_points += static_cast<double>(n);
      scanStats(s, *m.obs);
    }
    if (m.kind == SensorKind::Imu) rememberImu(m);
    return m;
  }

  void rememberImu(const Measurement& m) {
    imu_history.push_back(m);
    const double horizon = 2 * params.input.imu_tolerance_s + params.input.reorder_window_s + 1.0;
    while (!imu_history.empty() && imu_history.front().stamp_s < m.stamp_s - horizon) imu_history.pop_front();
  }

  /// wait = false: give up (nullopt, not the end) when a read brings nothing.
  std::optional<Measurement> popNext(bool wait = true) {
    for (;;) {
      if (auto m = buffer.popReady()) return m;
      const Read r = readRecord();
      if (r == Read::Done) break;
      if (r == Read::Nothing && !wait) return std::nullopt;
    }
    return buffer.popOldest();
  }

  std::optional<Measurement> next(bool wait = true) {
    while (auto m = popNext(wait)) {
      LabelStats& stats = report.labelStats(m->label, m->kind);
      if (applyVerdict(sensor(m->label).checker.checkOrder(m->stamp_s, m->record), *m, stats))
        return deliver(std::move(*m));
    }
    if (pending_error) {
      auto e = pending_error;
      pending_error = nullptr;
      std::rethrow_exception(e);
    }
    return std::nullopt;
  }

  ImuBracket imuBracket(double t) {
    const double tol = params.input.imu_tolerance_s;
    while (!source_done && buffer.newestStamp() < t + tol) readMore();
    ImuBracket b;
    auto consider = [&](const Measurement& m) {
      if (m.kind != SensorKind::Imu) return;
      if (m.stamp_s <= t && t - m.stamp_s <= tol && (!b.before || m.stamp_s > b.before->stamp_s)) b.before = m;
      if (m.stamp_s >= t && m.stamp_s - t <= tol && (!b.after || m.stamp_s < b.after->stamp_s)) b.after = m;
    };
    for (const auto& m : imu_history) consider(m);
    for (const auto& [stamp, m] : buffer.items()) consider(m);
    ++report.imu.queries;
    if (b.complete()) ++report.imu.bracketed;
    if (!b.before) ++report.imu.missing_before;
    if (!b.after) ++report.imu.missing_after;
    return b;
  }
};

MeasurementStream::MeasurementStream(const std::string& path, const IngestParams& params)
    : impl_(std::make_unique<Impl>(path, params)) {}
MeasurementStream::~MeasurementStream() = default;
MeasurementStream::MeasurementStream(MeasurementStream&&) noexcept = default;
MeasurementStream& MeasurementStream::operator=(MeasurementStream&&) noexcept = default;

MeasurementStream::MeasurementStream(std::unique_ptr<RecordSource> source, const IngestParams& params,
                                     const std::string& name)
    : impl_(std::make_unique<Impl>(std::move(source), params, name)) {}

std::optional<Measurement> MeasurementStream::next() { return impl_->next(); }
std::optional<Measurement> MeasurementStream::poll() { return impl_->next(false); }
bool MeasurementStream::ended() const {
  return impl_->source_done && impl_->buffer.empty() && !impl_->pending_error;
}
ImuBracket MeasurementStream::imuBracket(double stamp_s) { return impl_->imuBracket(stamp_s); }
const StreamReport& MeasurementStream::report() const { return impl_->report; }
double MeasurementStream::fractionRead() const {
  return impl_->source_done && impl_->report.complete ? 1.0 : impl_->source->fractionRead();
}

}  // namespace slamnav::io
