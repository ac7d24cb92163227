// [device.NAME] sections: the driver is built through MRPT's factory (ours
// included), and a bad driver name, a misspelt key (ours or the driver's) or a
// configuration the driver rejects is a ConfigError naming [section] key.
#include <gtest/gtest.h>
#include <mrpt/hwdrivers/CGenericSensor.h>

#include "slamnav/config/Loader.h"
#include "slamnav/live/DeviceConfig.h"
#include "slamnav/live/LiveConfig.h"

using namespace slamnav;

namespace {
const std::string kSena =
    std::string(SLAMNAV_MRPT_DATASETS) + "/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog";

std::vector<live::DeviceConfig> load(const std::string& text) {
  config::Loader loader(config::IniFile::fromString(text, "test.ini"));
  return live::loadDevices(loader);
}

common::ConfigError loadError(const std::string& text) {
  try {
    load(text);
  } catch (const common::ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return common::ConfigError("", "", "", "");
}

std::string replay(const std::string& extra) {
  return "[device.LOG]\ndriver = CSlamnavReplaySensor\nprocess_rate = 100\nfile = " + kSena + "\n" + extra;
}
}  // namespace

TEST(DeviceConfig, ReplaySensorIsInMrptsFactory) {
  live::registerSlamnavDrivers();
  const auto s = mrpt::hwdrivers::CGenericSensor::createSensorPtr("CSlamnavReplaySensor");
  ASSERT_TRUE(s);
  EXPECT_STREQ(s->GetRuntimeClass()->className, "CSlamnavReplaySensor");
}

TEST(DeviceConfig, ValidSectionsLoadWithDriverKeysChecked) {
  const auto devs = load(replay("speed = max\nrequired = false\n") +
                         "[device.LIDAR]\ndriver = CHokuyoURG\nprocess_rate = 40\nCOM_port_LIN = /dev/ttyACM0\n");
  ASSERT_EQ(devs.size(), 2u);
  EXPECT_EQ(devs[0].name, "LOG");
  EXPECT_FALSE(devs[0].params.required);
  EXPECT_TRUE(devs[0].driver_checked);
  EXPECT_NE(devs[0].driver_ini.find("sensorLabel = LOG"), std::string::npos);  // label defaults to the name
  EXPECT_EQ(devs[1].params.driver, "CHokuyoURG");
  EXPECT_TRUE(devs[1].driver_checked);
}

TEST(DeviceConfig, UnknownDriverNamesSectionKeyAndSuggests) {
  const auto e = loadError("[device.LIDAR]\ndriver = CHokuyoUGR\nprocess_rate = 10\n");
  EXPECT_EQ(e.section(), "device.LIDAR");
  EXPECT_EQ(e.key(), "driver");
  EXPECT_NE(std::string(e.what()).find("did you mean 'CHokuyoURG'"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("test.ini:2"), std::string::npos) << e.what();
}

TEST(DeviceConfig, MisspeltDriverKeyIsUnknown) {
  const auto e = loadError(replay("spede = max\n"));
  EXPECT_EQ(e.key(), "spede");
  EXPECT_NE(std::string(e.what()).find("did you mean 'speed'"), std::string::npos) << e.what();
  // MRPT's own drivers too: CHokuyoURG never reads "IP_DRI".
  const auto h = loadError(
      "[device.L]\ndriver = CHokuyoURG\nprocess_rate = 10\nCOM_port_LIN = ttyACM0\nIP_DRI = 192.168.0.10\n");
  EXPECT_EQ(h.key(), "IP_DRI");
  EXPECT_NE(std::string(h.what()).find("did you mean 'IP_DIR'"), std::string::npos) << h.what();
  // A driver that rejects its section (no port at all) is named too.
  const auto r = loadError("[device.L]\ndriver = CHokuyoURG\nprocess_rate = 10\nCOM_prot_LIN = ttyACM0\n");
  EXPECT_EQ(r.section(), "device.L");
  EXPECT_NE(std::string(r.what()).find("CHokuyoURG rejected its configuration"), std::string::npos) << r.what();
}

TEST(DeviceConfig, MisspeltOwnKeyIsUnknown) {
  const auto e = loadError(replay("requird = false\n"));
  EXPECT_EQ(e.key(), "requird");
  EXPECT_NE(std::string(e.what()).find("did you mean 'required'"), std::string::npos) << e.what();
}

TEST(DeviceConfig, BadValuesOfOurKeysAndRejectedDriverConfigs) {
  const auto e = loadError(replay("retry_initial_s = -1\n"));
  EXPECT_EQ(e.key(), "retry_initial_s");
  EXPECT_NE(std::string(e.what()).find("test.ini:5"), std::string::npos) << e.what();
  const auto r = loadError("[device.LOG]\ndriver = CSlamnavReplaySensor\nprocess_rate = 100\nspeed = fast\n");
  EXPECT_EQ(r.section(), "device.LOG");
  EXPECT_NE(std::string(r.what()).find("rejected its configuration"), std::string::npos) << r.what();
  const auto m = loadError("[device.X]\nprocess_rate = 1\n");
  EXPECT_EQ(m.key(), "driver");
}

TEST(DeviceConfig, LiveConfigNeedsADeviceAndKnowsEverySlamSection) {
  config::Loader empty(config::IniFile::fromString("[live]\n", "none.ini"));
  EXPECT_THROW(live::loadLiveConfig(empty), common::ConfigError);
  config::Loader ok(config::IniFile::fromString(replay("") + "[graph]\nloop_kernel = huber\n", "ok.ini"));
  EXPECT_NO_THROW(live::loadLiveConfig(ok));
  config::Loader bad(config::IniFile::fromString(replay("") + "[grpah]\n", "bad.ini"));
  EXPECT_THROW(live::loadLiveConfig(bad), common::ConfigError);
}
