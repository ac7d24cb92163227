#include <gtest/gtest.h>

#include "slamnav/config/Loader.h"
#include "slamnav/planning/AStarPlanner.h"
#include "slamnav/planning/DynamicLayer.h"
#include "slamnav/planning/Footprint.h"
#include "slamnav/planning/InflationLayer.h"
#include "slamnav/planning/PathSmoother.h"

using namespace slamnav;
using namespace slamnav::planning;

namespace {
config::Loader loaderFor(const std::string& text) { return config::Loader(config::IniFile::fromString(text, "t.ini")); }

template <class P>
std::string errorOf(const std::string& text) {
  try {
    auto l = loaderFor(text);
    l.load<P>("s");
  } catch (const common::ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(PlanningParams, DefaultsLoadAndValidate) {
  auto l = loaderFor("");
  EXPECT_NO_THROW(l.load<AStarParams>("astar"));
  EXPECT_NO_THROW(l.load<InflationParams>("inflation"));
  EXPECT_NO_THROW(l.load<DynamicLayerParams>("dynamic"));
  EXPECT_NO_THROW(l.load<FootprintParams>("footprint"));
  EXPECT_NO_THROW(l.load<PathSmootherParams>("smoother"));
  EXPECT_EQ(l.load<DynamicLayerParams>("d2").cost_gain, 100.0);
  EXPECT_EQ(l.load<DynamicLayerParams>("d3").cost_length_m, 2.0);
}

TEST(PlanningParams, BadValuesNameTheKey) {
  EXPECT_NE(errorOf<AStarParams>("[s]\ncost_weight = -1\n").find("cost_weight"), std::string::npos);
  EXPECT_NE(errorOf<AStarParams>("[s]\ncost_weigth = 1\n").find("did you mean 'cost_weight'"), std::string::npos);
  EXPECT_NE(errorOf<FootprintParams>("[s]\nshape = polygon\npolygon_xy_m = 1 1 2 1 2 2\n").find("polygon_xy_m"),
            std::string::npos);
  EXPECT_NE(errorOf<DynamicLayerParams>("[s]\ncost_cutoff = 150\n").find("cost_cutoff"), std::string::npos);
  EXPECT_EQ(errorOf<FootprintParams>("[s]\nshape = polygon\npolygon_xy_m = 0.3 0.2 -0.3 0.2 -0.3 -0.2 0.3 -0.2\n"), "");
}

TEST(PlanningParams, FootprintFromParams) {
  FootprintParams p;
  p.shape = "polygon";
  p.polygon_xy_m = {0.3, 0.2, -0.3, 0.2, -0.3, -0.2, 0.3, -0.2};
  const Footprint f = Footprint::fromParams(p);
  EXPECT_FALSE(f.isCircle());
  EXPECT_NEAR(f.inscribedRadius(), 0.2, 1e-12);
}
