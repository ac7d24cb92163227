// CARMEN logs, plain or gzip, line by line: lasers become CObservation2DRangeScan
// (true geometry, see CarmenGeometry.h), ODOM becomes CObservationOdometry, IMU
// becomes CObservationIMU,
// PARAM lines configure the lasers that follow, other line types are counted.
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/poses/CPose3D.h>

#include <cctype>
#include <cmath>
#include <map>

#include "ObservationAdapter.h"
#include "RecordSource.h"
#include "slamnav/common/Error.h"
#include "slamnav/io/CarmenGeometry.h"
#include "slamnav/io/CarmenParser.h"
#include "slamnav/io/TextFile.h"

namespace slamnav::io {
namespace {

using namespace mrpt::obs;

SourceMeasurement laserMeasurement(const CarmenLaser& laser, const CarmenScanGeometry& g,
                                   const CarmenParams& params, std::size_t line) {
  auto scan = std::make_shared<CObservation2DRangeScan>();
  scan->sensorLabel = laser.type;
  scan->timestamp = mrpt::Clock::fromDouble(laser.stamp_s);
  scan->aperture = static_cast<float>(g.aperture_rad);
  scan->rightToLeft = true;
  scan->maxRange = static_cast<float>(g.max_range_m);
  scan->sensorPose = mrpt::poses::CPose3D(g.T_base_scan.x, g.T_base_scan.y, 0.0, g.T_base_scan.yaw, 0.0, 0.0);
  scan->resizeScan(laser.ranges.size());
  std::size_t invalid = 0;
  for (std::size_t i = 0; i < laser.ranges.size(); ++i) {
    float r = laser.ranges[i];
    if (!std::isfinite(r)) {
      ++invalid;
      r = 0.0f;
    }
    scan->setScanRange(i, r);
    scan->setScanRangeValidity(i, r > params.min_range_m && r > 0.0f && r < g.max_range_m);
  }
  SourceMeasurement s = adaptObservation(scan, line);
  s.m.stamp_s = laser.stamp_s;  // exact, not rounded to MRPT's 100 ns ticks
  s.invalid_values = invalid;
  if (laser.has_poses) s.m.odometry = laser.robot_pose;
  return s;
}

SourceMeasurement odomMeasurement(const CarmenOdom& odom, std::size_t line) {
  auto o = std::make_shared<CObservationOdometry>();
  o->sensorLabel = "ODOM";
  o->timestamp = mrpt::Clock::fromDouble(odom.stamp_s);
  o->odometry = mrpt::poses::CPose2D(odom.pose.x, odom.pose.y, odom.pose.yaw);
  o->hasVelocities = true;
  o->velocityLocal.vx = odom.tv_mps;
  o->velocityLocal.omega = odom.rv_radps;
  SourceMeasurement s = adaptObservation(o, line);
  s.m.stamp_s = odom.stamp_s;
  return s;
}

SourceMeasurement imuMeasurement(const CarmenImu& imu, std::size_t line) {
  auto o = std::make_shared<CObservationIMU>();
  o->sensorLabel = "IMU";
  o->timestamp = mrpt::Clock::fromDouble(imu.stamp_s);
  const TIMUDataIndex acc[3] = {IMU_X_ACC, IMU_Y_ACC, IMU_Z_ACC};
  const TIMUDataIndex gyro[3] = {IMU_WX, IMU_WY, IMU_WZ};
  const TIMUDataIndex mag[3] = {IMU_MAG_X, IMU_MAG_Y, IMU_MAG_Z};
  const TIMUDataIndex quat[4] = {IMU_ORI_QUAT_W, IMU_ORI_QUAT_X, IMU_ORI_QUAT_Y, IMU_ORI_QUAT_Z};
  for (int i = 0; i < 3; ++i) {
    o->set(acc[i], imu.acc_mps2[i]);
    o->set(gyro[i], imu.gyro_radps[i]);
    o->set(mag[i], imu.mag[i]);
  }
  for (int i = 0; i < 4; ++i) o->set(quat[i], imu.quat_wxyz[i]);
  SourceMeasurement s = adaptObservation(o, line);
  s.m.stamp_s = imu.stamp_s;
  return s;
}

/// CARMEN message names are short upper-case identifiers (SYNC, TRUEPOS, NMEAGGA, ...).
bool looksLikeMessageName(const std::string& t) {
  if (t.empty() || t.size() > 32) return false;
  for (const char c : t)
    if (!(std::isupper(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_' ||
          c == '-'))
      return false;
  return true;
}

class CarmenSource : public RecordSource {
 public:
  CarmenSource(const std::string& path, const CarmenParams& params) : reader_(path), params_(params) {}

  std::optional<std::vector<SourceMeasurement>> read(StreamReport& report) override {
    const std::string* line = reader_.next();
    if (!line) return std::nullopt;
    const std::size_t n = reader_.lineNumber();
    report.records = n;
    std::vector<SourceMeasurement> out;
    CarmenLine parsed;
    try {
      parsed = parseCarmenLine(*line);
    } catch (const CarmenSyntaxError& e) {
      malformed(e.what(), n, report);
      return out;
    }
    if (auto* laser = std::get_if<CarmenLaser>(&parsed)) {
      out.push_back(laserMeasurement(*laser, carmenScanGeometry(*laser, params_, log_params_), params_, n));
    } else if (auto* odom = std::get_if<CarmenOdom>(&parsed)) {
      out.push_back(odomMeasurement(*odom, n));
    } else if (auto* imu = std::get_if<CarmenImu>(&parsed)) {
      out.push_back(imuMeasurement(*imu, n));
    } else if (auto* p = std::get_if<CarmenParam>(&parsed)) {
      log_params_[p->name] = p->value;
    } else if (auto* u = std::get_if<CarmenUnknown>(&parsed)) {
      report.unknown_lines[looksLikeMessageName(u->type) ? u->type : "(not a CARMEN message)"]++;
    }
    return out;
  }

  double fractionRead() const override { return reader_.fractionRead(); }
  std::string formatName() const override { return "carmen"; }

 private:
  void malformed(const std::string& problem, std::size_t line, StreamReport& report) {
    const bool cut = !reader_.lastLineTerminated();
    if (cut && params_.malformed_lines == "fail")
      throw common::TruncatedInputError(reader_.path(), line,
                                        "last line cut short (file truncated?): " + problem);
    if (params_.malformed_lines == "fail")
      throw common::InputError(reader_.path(), line,
                               "line " + std::to_string(line) + ": " + problem +
                                   " (set [carmen] malformed_lines = skip to skip such lines)");
    report.malformed_lines_skipped++;
    if (report.malformed_line_numbers.size() < StreamReport::kMaxListedIssues)
      report.malformed_line_numbers.push_back(line);
  }

  LineReader reader_;
  CarmenParams params_;
  std::map<std::string, std::string> log_params_;
};

}  // namespace

std::unique_ptr<RecordSource> openCarmenSource(const std::string& path, const CarmenParams& params) {
  return std::make_unique<CarmenSource>(path, params);
}

}  // namespace slamnav::io
