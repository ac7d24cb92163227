// CARMEN -> rawlog -> stream gives the same scans, stamps and odometry; MRPT's
// own rawlog-edit reads what we write; rawlog -> rawlog filters by time and label.
#include <gtest/gtest.h>

#include <mrpt/obs/CObservation2DRangeScan.h>

#include <cstdio>
#include <filesystem>
#include <map>

#include "slamnav/common/Error.h"
#include "slamnav/io/LogConverter.h"
#include "slamnav/io/MeasurementStream.h"

using namespace slamnav;

namespace {
const std::string kMrpt = SLAMNAV_MRPT_DATASETS;
const std::string kShared = SLAMNAV_SHARED_DATASETS;

std::string tempPath(const std::string& name) { return (std::filesystem::temp_directory_path() / name).string(); }

std::vector<io::Measurement> read(const std::string& path, io::SensorKind kind, const std::string& label = "") {
  io::MeasurementStream s(path, io::IngestParams{});
  std::vector<io::Measurement> out;
  while (auto m = s.next())
    if (m->kind == kind && (label.empty() || m->label == label)) out.push_back(*m);
  return out;
}

std::string runCommand(const std::string& cmd) {
  std::string out;
  if (FILE* p = popen((cmd + " 2>&1").c_str(), "r")) {
    char buf[4096];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  return out;
}

const auto& asScan(const io::Measurement& m) { return dynamic_cast<const mrpt::obs::CObservation2DRangeScan&>(*m.obs); }
}  // namespace

TEST(Convert, CarmenRoundTripKeepsScansStampsGeometryAndOdometry) {
  const std::string in = kShared + "/carmen/intel.log.gz";
  const std::string out = tempPath("slamnav_io_intel.rawlog.gz");
  const auto result = io::convertLog(in, out, io::IngestParams{}, io::ConvertOptions{});
  EXPECT_EQ(result.written, 1820u);
  const auto a = read(in, io::SensorKind::Scan2D);
  const auto b = read(out, io::SensorKind::Scan2D);
  const auto odo = read(out, io::SensorKind::WheelOdometry, "FLASER_ODOM");
  ASSERT_EQ(a.size(), 910u);
  ASSERT_EQ(b.size(), a.size());
  ASSERT_EQ(odo.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_NEAR(b[i].stamp_s, a[i].stamp_s, 1e-6) << i;
    ASSERT_EQ(b[i].label, "FLASER");
    const auto &sa = asScan(a[i]), &sb = asScan(b[i]);
    ASSERT_EQ(sb.getScanSize(), sa.getScanSize());
    ASSERT_FLOAT_EQ(sb.aperture, sa.aperture);
    ASSERT_NEAR(sb.sensorPose.yaw(), sa.sensorPose.yaw(), 1e-12);
    for (std::size_t k = 0; k < sa.getScanSize(); ++k) {
      ASSERT_EQ(sb.getScanRange(k), sa.getScanRange(k));
      ASSERT_EQ(sb.getScanRangeValidity(k), sa.getScanRangeValidity(k));
    }
    ASSERT_NEAR(odo[i].stamp_s, a[i].stamp_s, 1e-6);
    ASSERT_NEAR(odo[i].odometry->x, a[i].odometry->x, 1e-9);
    ASSERT_NEAR(odo[i].odometry->yaw, a[i].odometry->yaw, 1e-9);
  }
}

TEST(Convert, MrptRawlogEditReadsOurOutput) {
  if (runCommand("command -v rawlog-edit").empty()) GTEST_SKIP() << "rawlog-edit not installed";
  const std::string out = tempPath("slamnav_io_cli.rawlog");
  std::filesystem::remove(out);
  const std::string conv = runCommand(std::string(SLAMNAV_EXE) + " convert " + kShared +
                                      "/carmen/seattle.log.gz " + out + " --quiet");
  ASSERT_TRUE(std::filesystem::exists(out)) << conv;
  const std::string info = runCommand("rawlog-edit --info -i " + out);
  EXPECT_NE(info.find("Observations format               : Yes"), std::string::npos) << info;
  EXPECT_NE(info.find("Overall number of objects         : 482"), std::string::npos) << info;
  EXPECT_NE(info.find("FLASER /    241"), std::string::npos) << info;
}

TEST(Convert, RawlogToRawlogFiltersTimeRangeAndLabels) {
  const std::string in = kShared + "/radish/aces.clf.gz";
  const std::string out = tempPath("slamnav_io_aces_cut.rawlog");
  io::ConvertOptions o;
  o.from = io::parseTimeBound("+10", "--from");
  o.to = io::parseTimeBound("+20", "--to");
  o.labels = {"FLASER"};
  o.scan_odometry = false;
  const auto r = io::convertLog(in, out, io::IngestParams{}, o);
  const auto scans = read(out, io::SensorKind::Scan2D);
  ASSERT_EQ(scans.size(), r.written);
  EXPECT_EQ(r.written_per_label.size(), 1u);
  ASSERT_GT(scans.size(), 10u);
  const double t0 = read(in, io::SensorKind::WheelOdometry).front().stamp_s;  // ODOM comes first in aces
  EXPECT_GE(scans.front().stamp_s, t0 + 10 - 1e-6);
  EXPECT_LE(scans.back().stamp_s, t0 + 20 + 1e-6);
  EXPECT_TRUE(read(out, io::SensorKind::WheelOdometry).empty());
  EXPECT_THROW(io::parseTimeBound("ten", "--from"), common::UsageError);
}

TEST(Convert, FailedInputLeavesNoOutput) {
  const std::string out = tempPath("slamnav_io_never.rawlog");
  std::filesystem::remove(out);
  EXPECT_THROW(io::convertLog("/nonexistent.clf", out, io::IngestParams{}, io::ConvertOptions{}), common::InputError);
  EXPECT_FALSE(std::filesystem::exists(out));
}
