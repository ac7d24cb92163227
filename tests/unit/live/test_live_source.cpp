// The live path on the replay sensor, in process: devices in threads, the
// merge, MeasurementStream over the LiveSource, injected disconnects and
// clock jumps, and two devices merged in time order.
#include <gtest/gtest.h>

#include "slamnav/config/Loader.h"
#include "slamnav/io/MeasurementStream.h"
#include "slamnav/live/DeviceConfig.h"
#include "slamnav/live/LiveSource.h"

using namespace slamnav;

namespace {
const std::string kSena =
    std::string(SLAMNAV_MRPT_DATASETS) + "/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog";

std::vector<live::DeviceConfig> devices(const std::string& text) {
  config::Loader loader(config::IniFile::fromString(text, "test.ini"));
  return live::loadDevices(loader);
}

std::string replay(const std::string& name, const std::string& extra) {
  return "[device." + name + "]\ndriver = CSlamnavReplaySensor\nprocess_rate = 1000\nfile = " + kSena +
         "\nspeed = max\n" + extra;
}

struct Played {
  std::vector<io::Measurement> all;
  std::vector<live::DeviceStatus> status;
  io::StreamReport report;
};

Played play(const std::string& ini, live::LiveParams p = {}) {
  auto src = std::make_unique<live::LiveSource>(devices(ini), p);
  live::LiveSource* s = src.get();
  io::MeasurementStream stream(std::move(src), io::IngestParams{}, "live");
  s->start();
  Played out;
  while (!stream.ended())
    if (auto m = stream.poll()) out.all.push_back(*m);
  out.status = s->devices();
  out.report = stream.report();
  return out;
}

std::vector<io::Measurement> offline() {
  io::MeasurementStream stream(kSena, io::IngestParams{});
  std::vector<io::Measurement> v;
  while (auto m = stream.next()) v.push_back(*m);
  return v;
}
}  // namespace

TEST(LiveSource, ReplayDeliversExactlyWhatTheLogReaderDelivers) {
  const auto ref = offline();
  const Played live = play(replay("LOG", ""));
  ASSERT_EQ(live.all.size(), ref.size());
  for (std::size_t i = 0; i < ref.size(); ++i) {
    ASSERT_EQ(live.all[i].label, ref[i].label) << i;
    ASSERT_EQ(live.all[i].stamp_s, ref[i].stamp_s) << i;
    ASSERT_EQ(live.all[i].kind, ref[i].kind) << i;
  }
  ASSERT_EQ(live.status.size(), 1u);
  EXPECT_EQ(live.status[0].state, live::DeviceState::Finished);
  EXPECT_EQ(live.status[0].observations, ref.size());
}

TEST(LiveSource, TwoDevicesAreMergedInTimeOrder) {
  const auto ref = offline();
  std::set<std::string> labels;
  for (const auto& m : ref) labels.insert(m.label);
  ASSERT_GE(labels.size(), 2u);
  const std::string first = *labels.begin();
  std::string rest;
  for (auto it = std::next(labels.begin()); it != labels.end(); ++it) rest += (rest.empty() ? "" : ",") + *it;
  const Played live = play(replay("A", "labels = " + first + "\n") + replay("B", "labels = " + rest + "\n"));
  EXPECT_EQ(live.all.size(), ref.size());
  for (std::size_t i = 1; i < live.all.size(); ++i) ASSERT_LE(live.all[i - 1].stamp_s, live.all[i].stamp_s) << i;
  std::size_t late = 0;
  for (const auto& l : live.report.labels) late += l.dropped_late;
  EXPECT_EQ(late, 0u);
}

TEST(LiveSource, InjectedDisconnectIsReportedRetriedAndDataResumes) {
  const auto ref = offline();
  const Played live = play(replay("LOG",
                                  "fault_disconnect_at_obs = 100\nfault_disconnect_lost_obs = 20\n"
                                  "fault_disconnect_s = 0.3\nretry_initial_s = 0.05\n"));
  ASSERT_EQ(live.status.size(), 1u);
  const auto& s = live.status[0];
  EXPECT_EQ(s.disconnects, 1u);
  EXPECT_EQ(s.reconnects, 1u);
  EXPECT_GE(s.failures, 2u);  // the doProcess failure and at least one refused initialize
  EXPECT_EQ(s.state, live::DeviceState::Finished);
  EXPECT_EQ(live.all.size(), ref.size() - 20);
  bool reported = false;
  for (const auto& e : s.events) reported = reported || e.what.find("disconnected") != std::string::npos;
  EXPECT_TRUE(reported);
  EXPECT_GT(live.all.back().stamp_s, ref[ref.size() / 2].stamp_s);  // data after the outage
}

TEST(LiveSource, ClockJumpIsRebasedOrKeptAndCounted) {
  const auto ref = offline();
  const std::string fault = "fault_clock_jump_at_obs = 200\nfault_clock_jump_s = -30\n";
  const Played rebased = play(replay("LOG", fault));
  EXPECT_EQ(rebased.status[0].clock_jumps, 1u);
  EXPECT_EQ(rebased.all.size(), ref.size());  // nothing lost
  live::LiveParams keep;
  keep.clock_jump_policy = "keep";
  const Played kept = play(replay("LOG", fault), keep);
  EXPECT_EQ(kept.status[0].clock_jumps, 1u);
  std::size_t late = 0;
  for (const auto& l : kept.report.labels) late += l.dropped_late;
  EXPECT_GT(late, 0u);  // 30 s back in time: older than what already left, dropped by the stream
  EXPECT_EQ(kept.all.size() + late, ref.size());
}
