// Truncated and corrupt rawlogs: the stream delivers every record before the
// bad one, then stops with TruncatedInputError naming the file and record.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "slamnav/common/Error.h"
#include "slamnav/io/LogConverter.h"
#include "slamnav/io/MeasurementStream.h"

using namespace slamnav;

namespace {
const std::string kMrpt = SLAMNAV_MRPT_DATASETS;
const std::string kShared = SLAMNAV_SHARED_DATASETS;

std::string tempPath(const std::string& name) { return (std::filesystem::temp_directory_path() / name).string(); }

/// Copy the first `fraction` of the bytes of `src` to `dst`, plus 101 bytes so
/// that the cut does not fall on a record boundary (records here are 605 bytes).
void truncateCopy(const std::string& src, const std::string& dst, double fraction) {
  std::ifstream in(src, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(dst, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() * fraction) + 101);
}

struct Outcome {
  std::vector<io::Measurement> delivered;
  std::optional<common::TruncatedInputError> error;
};

Outcome readAll(const std::string& path) {
  io::MeasurementStream s(path, io::IngestParams{});
  Outcome o;
  try {
    while (auto m = s.next()) o.delivered.push_back(*m);
  } catch (const common::TruncatedInputError& e) {
    o.error = e;
  }
  return o;
}

/// An observations-only rawlog (plain or gz) made from a real CARMEN log.
std::string observationsRawlog(const std::string& name) {
  const std::string path = tempPath(name);
  io::convertLog(kShared + "/carmen/aces.log.gz", path, io::IngestParams{}, io::ConvertOptions{});
  return path;
}
}  // namespace

TEST(Truncated, PlainRawlogStopsAtTheCutRecordAfterDeliveringAllBefore) {
  const std::string full = observationsRawlog("slamnav_io_full.rawlog");
  const Outcome whole = readAll(full);
  ASSERT_FALSE(whole.error);
  ASSERT_EQ(whole.delivered.size(), 880u);  // 440 scans + their odometry
  const std::string cut = tempPath("slamnav_io_cut.rawlog");
  truncateCopy(full, cut, 0.6);
  const Outcome o = readAll(cut);
  ASSERT_TRUE(o.error);
  EXPECT_NE(std::string(o.error->what()).find(cut), std::string::npos);
  EXPECT_NE(std::string(o.error->what()).find("record " + std::to_string(o.error->record())), std::string::npos);
  // One observation per record: exactly the records before the cut were delivered, unchanged.
  ASSERT_EQ(o.delivered.size(), o.error->record());
  EXPECT_GT(o.delivered.size(), 400u);
  for (std::size_t i = 0; i < o.delivered.size(); ++i) {
    ASSERT_EQ(o.delivered[i].stamp_s, whole.delivered[i].stamp_s) << i;
    ASSERT_EQ(o.delivered[i].label, whole.delivered[i].label) << i;
  }
}

TEST(Truncated, GzipRawlogCutMidStreamIsATruncation) {
  const std::string full = observationsRawlog("slamnav_io_full.rawlog.gz");
  const std::string cut = tempPath("slamnav_io_cut.rawlog.gz");
  truncateCopy(full, cut, 0.5);
  const Outcome o = readAll(cut);
  ASSERT_TRUE(o.error);
  EXPECT_GT(o.delivered.size(), 100u);
  EXPECT_LE(o.delivered.size(), o.error->record());
}

TEST(Truncated, ActionFrameRawlogCutKeepsTheEarlierFrames) {
  const std::string cut = tempPath("slamnav_io_sena_cut.rawlog");
  truncateCopy(kMrpt + "/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog", cut, 0.5);
  const Outcome o = readAll(cut);
  ASSERT_TRUE(o.error);
  EXPECT_GT(o.error->record(), 100u);
  EXPECT_LT(o.error->record(), 449u);
  std::size_t scans = 0;
  for (const auto& m : o.delivered) {
    EXPECT_LT(m.record, o.error->record());
    scans += m.kind == io::SensorKind::Scan2D;
  }
  EXPECT_EQ(scans, (o.error->record() + 1) / 2);  // frames sit at the even records
}

TEST(Truncated, GarbageIsNotARawlogAndSaysSo) {
  const std::string path = tempPath("slamnav_io_garbage.rawlog");
  std::ofstream(path, std::ios::binary) << std::string("\x01\x02\x03\xff\xfe garbage bytes", 20);
  const Outcome o = readAll(path);
  ASSERT_TRUE(o.error);
  EXPECT_EQ(o.error->record(), 0u);
  EXPECT_TRUE(o.delivered.empty());
}

TEST(Truncated, ConvertLeavesNoOutputUnlessAskedToSalvage) {
  const std::string cut = tempPath("slamnav_io_sena_cut2.rawlog");
  truncateCopy(kMrpt + "/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog", cut, 0.5);
  const std::string out = tempPath("slamnav_io_salvaged.rawlog");
  std::filesystem::remove(out);
  EXPECT_THROW(io::convertLog(cut, out, io::IngestParams{}, io::ConvertOptions{}), common::TruncatedInputError);
  EXPECT_FALSE(std::filesystem::exists(out));
  io::ConvertOptions salvage;
  salvage.salvage = true;
  const auto r = io::convertLog(cut, out, io::IngestParams{}, salvage);
  EXPECT_NE(r.input_error.find("record"), std::string::npos);
  EXPECT_GT(r.written, 100u);
  const Outcome back = readAll(out);
  EXPECT_FALSE(back.error);
  EXPECT_EQ(back.delivered.size(), r.written);
}
