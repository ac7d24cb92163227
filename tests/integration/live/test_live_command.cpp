// `slamnav live` end to end on the replay sensor (the exact live path): the
// trajectory equals `slamnav map` on the same rawlog, the recording replays to
// the same result, injected faults are survived and reported, a SIGKILL leaves
// a readable recording, every preset passes --dry-run, bad configs are typed errors.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "slamnav/common/Error.h"
#include "slamnav/io/MeasurementStream.h"

#include "LiveCli.h"

namespace fs = std::filesystem;
using namespace slamnav;

namespace {
const std::string kExe = SLAMNAV_EXE;
const std::string kSrc = SLAMNAV_SOURCE_DIR;
const std::string kSena =
    std::string(SLAMNAV_MRPT_DATASETS) + "/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog";

using slamnav::test::CliRun;
using slamnav::test::slurp;

CliRun run(const std::string& args) { return slamnav::test::runSlamnav(args, "live_cli.log"); }

std::string dir(const std::string& name) { return slamnav::test::freshDir(name); }

/// The text of an INI with [section] key = value set (replaced, or added under the header).
std::string setKey(std::string text, const std::string& section, const std::string& key, const std::string& value) {
  const std::string header = "[" + section + "]\n";
  auto at = text.find(header);
  if (at == std::string::npos) return text + "\n" + header + key + " = " + value + "\n";
  const auto body = at + header.size();
  const auto end = text.find("\n[", body);
  std::istringstream lines(text.substr(body, end == std::string::npos ? std::string::npos : end - body));
  std::string out, line;
  bool done = false;
  while (std::getline(lines, line)) {
    const auto eq = line.find('=');
    std::string k = eq == std::string::npos ? "" : line.substr(0, eq);
    k.erase(k.find_last_not_of(" \t") + 1);
    if (!done && k == key) {
      out += key + " = " + value + "\n";
      done = true;
    } else {
      out += line + "\n";
    }
  }
  if (!done) out = key + " = " + value + "\n" + out;
  return text.substr(0, body) + out + (end == std::string::npos ? "" : text.substr(end + 1));
}

std::string writeIni(const std::string& name, const std::string& text) {
  const std::string p = (fs::temp_directory_path() / name).string();
  std::ofstream(p) << text;
  return p;
}

// A copy in TMPDIR: the navigator's INI it names (relative to ini/) made absolute.
std::string replayIni() {
  return setKey(slurp(kSrc + "/ini/live-replay.ini"), "live", "navigation_config", kSrc + "/ini/navigate.ini");
}

struct Pose {
  double t, x, y, yaw;
};
std::vector<Pose> readTum(const std::string& path) {
  std::vector<Pose> v;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    double t, x, y, z, qx, qy, qz, qw;
    ss >> t >> x >> y >> z >> qx >> qy >> qz >> qw;
    v.push_back({t, x, y, 2 * std::atan2(qz, qw)});
  }
  return v;
}

/// Largest position difference between two trajectories with the same stamps.
double maxDifference(const std::vector<Pose>& a, const std::vector<Pose>& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    EXPECT_NEAR(a[i].t, b[i].t, 1e-6) << i;
    worst = std::max(worst, std::hypot(a[i].x - b[i].x, a[i].y - b[i].y));
  }
  return worst;
}

std::string offlineSena() {
  static const std::string out = [] {
    const std::string d = dir("map_sena");
    const CliRun r = run("map --config " + kSrc + "/ini/slam-2d.ini --input \"" + kSena + "\" --out " + d);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return d;
  }();
  return out;
}
}  // namespace

TEST(LiveCommand, ReplayOfSenaEqualsSlamnavMapAndTheRecordingReplaysToTheSame) {
  const std::string live = dir("live_sena");
  const CliRun r = run("live --config " + kSrc + "/ini/live-replay.ini --out " + live);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto offline = readTum(offlineSena() + "/trajectory.tum");
  const auto online = readTum(live + "/trajectory.tum");
  ASSERT_GT(offline.size(), 200u);
  EXPECT_LT(maxDifference(online, offline), 1e-6);
  for (const char* f : {"effective.ini", "report.json", "recording.rawlog", "map.gridmap.gz", "keyframes.tum"})
    EXPECT_TRUE(fs::exists(live + "/" + f)) << f;
  const std::string report = slurp(live + "/report.json");
  EXPECT_NE(report.find("\"real_time_factor\""), std::string::npos);
  EXPECT_NE(report.find("\"recorded\""), std::string::npos);

  const std::string again = dir("map_recording");
  const CliRun m = run("map --config " + kSrc + "/ini/slam-2d.ini --input " + live + "/recording.rawlog --out " + again);
  ASSERT_EQ(m.exit_code, 0) << m.output;
  EXPECT_LT(maxDifference(readTum(again + "/trajectory.tum"), offline), 1e-6);
}

TEST(LiveCommand, DisconnectIsReportedRetriedMappingGoesOnAndTheBaseIsStopped) {
  std::string ini = replayIni();
  ini = setKey(ini, "device.SENA", "fault_disconnect_at_obs", "150");
  ini = setKey(ini, "device.SENA", "fault_disconnect_lost_obs", "10");
  ini = setKey(ini, "device.SENA", "fault_disconnect_s", "0.6");
  ini = setKey(ini, "device.SENA", "retry_initial_s", "0.1");
  ini = setKey(ini, "live", "sensor_timeout_ms", "200");
  ini = setKey(ini, "base", "type", "sim");
  const std::string out = dir("live_disconnect");
  const CliRun r = run("live --config " + writeIni("disconnect.ini", ini) + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("SENA: disconnected"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("SENA: reconnected"), std::string::npos) << r.output;
  const std::string report = slurp(out + "/report.json");
  EXPECT_NE(report.find("\"disconnects\": 1"), std::string::npos) << report;
  EXPECT_NE(report.find("\"reconnects\": 1"), std::string::npos) << report;
  EXPECT_NE(report.find("emergency stop: lost SENA"), std::string::npos) << report;
  EXPECT_NE(report.find("emergency stop released"), std::string::npos) << report;
  // Mapping went on after the outage: poses up to the end of the log.
  const auto offline = readTum(offlineSena() + "/trajectory.tum");
  const auto online = readTum(out + "/trajectory.tum");
  ASSERT_GT(online.size(), offline.size() / 2);
  EXPECT_LT(online.size(), offline.size());
  EXPECT_NEAR(online.back().t, offline.back().t, 1e-6);
}

TEST(LiveCommand, RealTimeReplayReportsItsRealTimeFactor) {
  std::string ini = setKey(replayIni(), "device.SENA", "speed", "1");
  ini = setKey(ini, "device.SENA", "max_duration_s", "2");
  const std::string out = dir("live_rt");
  const CliRun r = run("live --config " + writeIni("rt.ini", ini) + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string report = slurp(out + "/report.json");
  const auto at = report.find("\"real_time_factor\": ");
  ASSERT_NE(at, std::string::npos);
  const double rtf = std::stod(report.substr(at + 20));
  EXPECT_GT(rtf, 0.0);
  EXPECT_LT(rtf, 1.2);  // paced: sensor time cannot run ahead of the wall clock
  EXPECT_NE(r.output.find("rtf "), std::string::npos) << r.output;  // the status line
}

TEST(LiveCommand, SigkillDuringLiveRecordingLeavesAReadableRecording) {
  const std::string ini = writeIni("kill.ini", setKey(replayIni(), "device.SENA", "speed", "1"));
  const std::string out = dir("live_killed");
  fs::create_directories(out);
  const pid_t pid = fork();
  if (pid == 0) {
    freopen("/dev/null", "w", stderr);
    freopen("/dev/null", "w", stdout);
    execl(kExe.c_str(), kExe.c_str(), "live", "--config", ini.c_str(), "--out", out.c_str(), (char*)nullptr);
    _exit(127);
  }
  // Kill once the recording holds a few seconds of data (not after a fixed
  // sleep: on a loaded machine start-up alone can take seconds).
  const std::string recording = out + "/recording.rawlog";
  for (int i = 0; i < 600; ++i) {
    std::error_code ec;
    if (fs::file_size(recording, ec) > 40000 && !ec) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  io::MeasurementStream stream(recording, io::IngestParams{});
  std::size_t n = 0;
  try {
    while (stream.next()) ++n;
  } catch (const common::TruncatedInputError&) {
    // the record being written when killed: allowed, everything before it was delivered
  }
  EXPECT_GT(n, 10u);  // 40 kB of SENA at real time
}

TEST(LiveCommand, EveryPresetPassesDryRun) {
  std::size_t presets = 0;
  for (const auto& e : fs::directory_iterator(kSrc + "/ini")) {
    const std::string name = e.path().filename().string();
    if (name.rfind("live-", 0) != 0) continue;
    ++presets;
    const CliRun r = run("live --config " + e.path().string() + " --dry-run");
    EXPECT_EQ(r.exit_code, 0) << name << "\n" << r.output;
    EXPECT_NE(r.output.find("is valid"), std::string::npos) << r.output;
  }
  EXPECT_GE(presets, 4u);
}

TEST(LiveCommand, BadDriverAndUnknownKeyAreTypedErrorsNamingSectionAndKey) {
  const CliRun bad = run("live --dry-run --config " +
                         writeIni("bad_driver.ini", setKey(replayIni(), "device.SENA", "driver", "CHokuyoUGR")));
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("[device.SENA] driver"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("did you mean 'CHokuyoURG'"), std::string::npos) << bad.output;
  const CliRun key =
      run("live --dry-run --config " + writeIni("bad_key.ini", setKey(replayIni(), "device.SENA", "sped", "max")));
  EXPECT_NE(key.exit_code, 0);
  EXPECT_NE(key.output.find("[device.SENA] sped"), std::string::npos) << key.output;
  const CliRun live =
      run("live --dry-run --config " + writeIni("bad_live.ini", setKey(replayIni(), "live", "merge_wait", "1")));
  EXPECT_NE(live.exit_code, 0);
  EXPECT_NE(live.output.find("merge_wait_ms"), std::string::npos) << live.output;
}
