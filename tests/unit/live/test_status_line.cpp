// The status line shows per-device rates from consecutive snapshots, drops, rtf and e-stop.
#include <gtest/gtest.h>

#include "slamnav/live/StatusLine.h"

using namespace slamnav::live;

TEST(StatusLine, RatesDropsRealTimeFactorAndEstop) {
  LiveSnapshot s;
  s.devices.resize(2);
  s.devices[0].name = "LIDAR";
  s.devices[0].state = DeviceState::Working;
  s.devices[1].name = "IMU";
  s.devices[1].state = DeviceState::Retrying;
  s.queue_drops = {0, 3};
  StatusLine line;
  s.wall_s = 1.0;
  line.update(s);
  s.wall_s = 2.0;
  s.devices[0].observations = 10;
  s.devices[1].observations = 100;
  s.data_span_s = 4.0;
  s.data_wall_s = 2.0;
  s.stream_drops = 2;
  s.estop = true;
  const std::string l = line.update(s);
  EXPECT_NE(l.find("LIDAR 10.0 Hz"), std::string::npos) << l;
  EXPECT_NE(l.find("IMU 100.0 Hz (retrying)"), std::string::npos) << l;
  EXPECT_NE(l.find("dropped 5"), std::string::npos) << l;
  EXPECT_NE(l.find("rtf 2.00x"), std::string::npos) << l;
  EXPECT_NE(l.find("E-STOP"), std::string::npos) << l;
  EXPECT_DOUBLE_EQ(realTimeFactor(s), 2.0);
}
