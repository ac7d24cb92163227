// Recorder: every record written reads back through MeasurementStream, plain
// and gzip, including after the writing process was killed with SIGKILL.
#include <gtest/gtest.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "slamnav/common/Error.h"
#include "slamnav/io/MeasurementStream.h"
#include "slamnav/live/Recorder.h"

namespace fs = std::filesystem;
using namespace slamnav;

namespace {

mrpt::obs::CObservation2DRangeScan scan(int i) {
  mrpt::obs::CObservation2DRangeScan s;
  s.sensorLabel = "LIDAR";
  s.timestamp = mrpt::Clock::fromDouble(1.6e9 + 0.1 * i);
  s.aperture = static_cast<float>(M_PI);
  s.maxRange = 30;
  s.resizeScan(361);
  for (int k = 0; k < 361; ++k) s.setScanRange(k, 1.0f + 0.01f * ((k + i) % 100)), s.setScanRangeValidity(k, true);
  return s;
}

struct ReadBack {
  std::size_t delivered = 0;
  bool truncated = false;
  double last_stamp = 0;
};

ReadBack readBack(const std::string& path) {
  ReadBack r;
  io::MeasurementStream stream(path, io::IngestParams{});
  try {
    while (auto m = stream.next()) {
      ++r.delivered;
      r.last_stamp = m->stamp_s;
    }
  } catch (const common::TruncatedInputError&) {
    r.truncated = true;
  }
  return r;
}

/// A child records scans until killed; returns how many it reported complete before the kill.
std::size_t recordUntilKilled(const std::string& path, std::size_t wait_for) {
  int fds[2];
  EXPECT_EQ(pipe(fds), 0);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    live::Recorder rec(path);
    for (int i = 0;; ++i) {
      rec.write(scan(i));
      const std::uint32_t n = static_cast<std::uint32_t>(rec.records());
      if (::write(fds[1], &n, sizeof n) != sizeof n) _exit(3);
    }
  }
  close(fds[1]);
  std::uint32_t n = 0;
  while (n < wait_for && ::read(fds[0], &n, sizeof n) == sizeof n) {
  }
  kill(pid, SIGKILL);
  // Drain what the child reported before it died: those records were complete.
  std::uint32_t m = 0;
  while (::read(fds[0], &m, sizeof m) == sizeof m) n = m;
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status));
  return n;
}

}  // namespace

TEST(Recorder, EveryRecordReadsBackPlainAndGzip) {
  for (const std::string name : {"rec.rawlog", "rec.rawlog.gz"}) {
    const std::string path = (fs::temp_directory_path() / name).string();
    {
      live::Recorder rec(path);
      for (int i = 0; i < 50; ++i) rec.write(scan(i));
      EXPECT_EQ(rec.records(), 50u);
    }
    const ReadBack r = readBack(path);
    EXPECT_EQ(r.delivered, 50u) << name;
    EXPECT_FALSE(r.truncated) << name;
    EXPECT_NEAR(r.last_stamp, 1.6e9 + 4.9, 1e-3);
  }
}

TEST(Recorder, SigkillLosesAtMostTheRecordBeingWritten) {
  for (const std::string name : {"killed.rawlog", "killed.rawlog.gz"}) {
    SCOPED_TRACE(name);
    const std::string path = (fs::temp_directory_path() / name).string();
    const std::size_t complete = recordUntilKilled(path, 300);
    ASSERT_GE(complete, 300u);
    const ReadBack r = readBack(path);
    // Every record the child finished is there; one more may have been completed
    // after its last report, the one being written when killed may be cut.
    EXPECT_GE(r.delivered, complete);
    EXPECT_LE(r.delivered, complete + 1);
  }
}

TEST(Recorder, UnwritablePathIsATypedErrorNamingIt) {
  try {
    live::Recorder rec("/nonexistent-dir/x.rawlog");
    FAIL() << "no error";
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.rawlog"), std::string::npos);
  }
}
