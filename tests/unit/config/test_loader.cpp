#include <gtest/gtest.h>

#include "slamnav/config/Loader.h"

using namespace slamnav;

namespace {
struct DemoParams {
  double max_gap_s = 1.0;
  int window = 5;
  bool enabled = true;
  std::string policy = "drop";
  std::vector<double> pose = {0, 0, 0};

  template <class V>
  void visit(V& v) {
    v.field("max_gap_s", max_gap_s, "largest gap", config::positive());
    v.field("window", window, "window size", config::between(1, 100));
    v.field("enabled", enabled, "on/off");
    v.field("policy", policy, "what to do", config::Choices{{"drop", "keep", "repair"}});
    v.field("pose", pose, "x y yaw");
  }
  void validate() const {
    if (pose.size() != 3) throw config::InvalidParam("pose", "needs exactly 3 numbers");
  }
};

config::Loader loaderFor(const std::string& text) {
  return config::Loader(config::IniFile::fromString(text, "test.ini"));
}

std::string errorOf(const std::string& text) {
  try {
    auto l = loaderFor(text);
    l.load<DemoParams>("demo");
    l.finish();
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Loader, ReadsValuesAndKeepsDefaults) {
  auto l = loaderFor("[demo]\nmax_gap_s = 0.25\npolicy = keep\npose = 1 2 0.5\n");
  const auto p = l.load<DemoParams>("demo");
  EXPECT_DOUBLE_EQ(p.max_gap_s, 0.25);
  EXPECT_EQ(p.policy, "keep");
  EXPECT_EQ(p.window, 5);
  ASSERT_EQ(p.pose.size(), 3u);
  EXPECT_DOUBLE_EQ(p.pose[2], 0.5);
  l.finish();
}

TEST(Loader, UnknownKeyNamesFileSectionKeyAndSuggests) {
  const std::string e = errorOf("[demo]\nmax_gap = 2\n");
  EXPECT_NE(e.find("test.ini:2"), std::string::npos) << e;
  EXPECT_NE(e.find("[demo] max_gap"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'max_gap_s'"), std::string::npos) << e;
}

TEST(Loader, MalformedNumbersAreErrors) {
  EXPECT_NE(errorOf("[demo]\nmax_gap_s = 0.5s\n").find("expected a number"), std::string::npos);
  EXPECT_NE(errorOf("[demo]\nwindow = 2.5\n").find("expected an integer"), std::string::npos);
  EXPECT_NE(errorOf("[demo]\nenabled = maybe\n").find("expected true or false"), std::string::npos);
  EXPECT_NE(errorOf("[demo]\nmax_gap_s = nan\n").find("expected a number"), std::string::npos);
  EXPECT_NE(errorOf("[demo]\npose = 1 x 3\n").find("list of numbers"), std::string::npos);
}

TEST(Loader, OutOfRangeAndBadChoiceAreErrors) {
  EXPECT_NE(errorOf("[demo]\nmax_gap_s = 0\n").find("out of range"), std::string::npos);
  EXPECT_NE(errorOf("[demo]\nwindow = 101\n").find("out of range"), std::string::npos);
  const std::string e = errorOf("[demo]\npolicy = repiar\n");
  EXPECT_NE(e.find("did you mean 'repair'"), std::string::npos) << e;
}

TEST(Loader, ValidateErrorsNameTheKey) {
  const std::string e = errorOf("[demo]\npose = 1 2\n");
  EXPECT_NE(e.find("[demo] pose: needs exactly 3"), std::string::npos) << e;
}

TEST(Loader, UnknownSectionIsAnError) {
  const std::string e = errorOf("[demo]\n[dmeo2]\n");
  EXPECT_NE(e.find("[dmeo2]"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown section"), std::string::npos) << e;
}

TEST(Loader, EffectiveConfigHasEveryKeyAndReloadsIdentically) {
  auto l = loaderFor("[demo]\nwindow = 7\n");
  const auto p = l.load<DemoParams>("demo");
  const std::string ini = l.effective().toIni();
  for (const char* k : {"max_gap_s", "window", "enabled", "policy", "pose"})
    EXPECT_NE(ini.find(std::string(k) + " = "), std::string::npos) << k;
  auto again = config::Loader(config::IniFile::fromString(ini, "effective.ini"));
  const auto q = again.load<DemoParams>("demo");
  again.finish();
  EXPECT_EQ(q.window, 7);
  EXPECT_EQ(q.max_gap_s, p.max_gap_s);
  EXPECT_EQ(again.effective().toIni(), ini);
}

TEST(Loader, MissingSectionGivesDefaults) {
  config::Loader l;
  const auto p = l.load<DemoParams>("demo");
  EXPECT_EQ(p.window, 5);
  EXPECT_EQ(l.effective().value("demo", "policy").value_or(""), "drop");
}

TEST(Suggest, FindsNearMissesOnly) {
  EXPECT_EQ(config::didYouMean("max_itres", {"max_iterations", "max_iters", "min_range_m"}), "max_iters");
  EXPECT_EQ(config::didYouMean("zzzzzz", {"max_iterations", "min_range_m"}), "");
}
