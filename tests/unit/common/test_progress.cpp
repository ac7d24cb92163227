#include <gtest/gtest.h>

#include "slamnav/common/Progress.h"

using namespace slamnav::common;

TEST(Progress, LineShowsFractionRateAndEta) {
  Progress p("reading", 200.0, "records", nullptr);
  p.update(50.0, 10);
  const std::string l = p.line();
  EXPECT_NE(l.find("25.0 %"), std::string::npos) << l;
  EXPECT_NE(l.find("ETA"), std::string::npos) << l;
  EXPECT_NE(l.find("records/s"), std::string::npos) << l;
}

TEST(Progress, FormatsDurations) {
  EXPECT_EQ(formatDuration(3725), "1:02:05");
  EXPECT_EQ(formatDuration(-1), "?:??:??");
}
