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

#include <cmath>

#include "slamnav/common/Json.h"

TEST(Json, DumpsNestedDocumentsInOrderAndEscapes) {
  Json j = Json::object();
  j["name"] = "a \"quoted\"\nline";
  j["count"] = 3;
  j["ratio"] = 0.5;
  j["bad"] = std::nan("");
  j["ok"] = true;
  j["list"].push(1);
  j["list"].push(2);
  j["list"].push(Json::object())["x"] = 1.25;
  EXPECT_EQ(j.dump(0),
            "{\"name\":\"a \\\"quoted\\\"\\nline\",\"count\":3,\"ratio\":0.5,\"bad\":null,\"ok\":true,"
            "\"list\":[1,2,{\"x\":1.25}]}");
}

TEST(Json, NumbersReadBackExactly) {
  Json j = Json::object();
  j["stamp"] = 1137834225.713386;
  j["small"] = 0.1;
  EXPECT_EQ(j.dump(0), "{\"stamp\":1137834225.713386,\"small\":0.1}");
}
