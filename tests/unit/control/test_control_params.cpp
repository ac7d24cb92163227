#include <gtest/gtest.h>

#include "slamnav/config/Loader.h"
#include "slamnav/control/BackUpRecovery.h"
#include "slamnav/control/CriticFactory.h"
#include "slamnav/control/DwaParams.h"
#include "slamnav/control/GoalChecker.h"
#include "slamnav/control/OscillationDetector.h"
#include "slamnav/control/RotateRecovery.h"

using namespace slamnav;
using namespace slamnav::control;

namespace {
template <class P>
std::string errorOf(const std::string& text) {
  try {
    config::Loader l(config::IniFile::fromString(text, "c.ini"));
    l.load<P>("s");
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ControlParams, SeedDefaults) {
  config::Loader l;
  const auto dwa = l.load<DwaParams>("dwa");
  EXPECT_EQ(dwa.max_v_mps, 0.5);
  EXPECT_EQ(dwa.max_w_radps, 1.0);
  EXPECT_EQ(dwa.acc_v_mps2, 0.8);
  EXPECT_EQ(dwa.acc_w_radps2, 2.0);
  EXPECT_EQ(dwa.sim_time_s, 3.0);
  const auto c = l.load<CriticParams>("critics");
  EXPECT_EQ(c.goal_distance_weight, 0.4);
  EXPECT_EQ(c.clearance_weight, 0.3);
  EXPECT_EQ(c.speed_weight, 0.2);
  EXPECT_EQ(c.smoothness_weight, 0.1);
  EXPECT_EQ(makeCritics(c).size(), 5u);
  EXPECT_NO_THROW(l.load<GoalCheckerParams>("goal"));
  EXPECT_NO_THROW(l.load<OscillationParams>("osc"));
  EXPECT_NO_THROW(l.load<RotateRecoveryParams>("spin"));
  EXPECT_NO_THROW(l.load<BackUpRecoveryParams>("backup"));
}

TEST(ControlParams, StrictErrors) {
  EXPECT_NE(errorOf<CriticParams>("[s]\ncritics = goal_distance obstacle\n").find("unknown critic 'obstacle'"),
            std::string::npos);
  EXPECT_NE(errorOf<DwaParams>("[s]\nmin_v_mps = 0.6\n").find("min_v_mps"), std::string::npos);
  EXPECT_NE(errorOf<DwaParams>("[s]\nmax_v = 1\n").find("[s] max_v"), std::string::npos);
  EXPECT_EQ(errorOf<CriticParams>("[s]\ncritics = speed clearance\n"), "");
}

TEST(ControlParams, FactoryHonoursTheListAndWeights) {
  CriticParams p;
  p.critics = "clearance speed";
  p.speed_weight = 0.7;
  const CriticList list = makeCritics(p);
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0]->name(), "clearance");
  EXPECT_EQ(list[1]->name(), "speed");
  EXPECT_EQ(list[1]->weight(), 0.7);
}
