// Command-line task input of `slamnav live`: poses and goals parsed strictly,
// a goals file's bad line named FILE:LINE, a bad map path named.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "slamnav/common/Error.h"
#include "slamnav/live/Goals.h"
#include "slamnav/sim/WorldMap.h"

using namespace slamnav;
using namespace slamnav::live;
namespace fs = std::filesystem;

namespace {
std::string file(const std::string& name, const std::string& text) {
  const std::string p = (fs::temp_directory_path() / name).string();
  std::ofstream(p) << text;
  return p;
}
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const common::Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(LiveGoals, PosesAndGoalsParseWithDegrees) {
  const common::Pose2 p = parsePose("1.5,-2,90", "initial-pose");
  EXPECT_DOUBLE_EQ(p.x, 1.5);
  EXPECT_DOUBLE_EQ(p.y, -2);
  EXPECT_NEAR(p.yaw, M_PI / 2, 1e-12);
  const LiveGoal a = parseGoal("3,4");
  EXPECT_FALSE(a.yaw_rad);
  const LiveGoal b = parseGoal("3,4,-180");
  ASSERT_TRUE(b.yaw_rad);
  EXPECT_NEAR(std::abs(*b.yaw_rad), M_PI, 1e-12);
  EXPECT_THROW(parseGoal("3"), common::UsageError);
  EXPECT_THROW(parseGoal("3,4,5,6"), common::UsageError);
  EXPECT_THROW(parseGoal("3,y"), common::UsageError);
  EXPECT_THROW(parsePose("1,2", "initial-pose"), common::UsageError);
  EXPECT_NE(errorOf([] { parsePose("1,2,nan", "initial-pose"); }).find("--initial-pose"), std::string::npos);
}

TEST(LiveGoals, GoalsFileSkipsCommentsAndNamesTheBadLine) {
  const auto goals = loadGoalsFile(file("ok_goals.txt", "# route\n3 8\n\n  10 2 45  # with heading\n"));
  ASSERT_EQ(goals.size(), 2u);
  EXPECT_DOUBLE_EQ(goals[1].x, 10);
  EXPECT_NEAR(*goals[1].yaw_rad, M_PI / 4, 1e-12);
  EXPECT_NE(goals[1].origin.find("ok_goals.txt:4"), std::string::npos);
  const std::string bad = file("bad_goals.txt", "3 8\n3 8 0 1\n");
  const std::string e = errorOf([&] { loadGoalsFile(bad); });
  EXPECT_NE(e.find(bad + ":2: expected 'x y [yaw_deg]'"), std::string::npos) << e;
  EXPECT_THROW(loadGoalsFile(file("empty_goals.txt", "# nothing\n")), common::InputError);
  EXPECT_THROW(loadGoalsFile("/nonexistent/goals.txt"), common::InputError);
}

TEST(LiveGoals, PriorMapFromYamlFolderOrTypedError) {
  const std::string src = SLAMNAV_SOURCE_DIR;
  const auto map = loadPriorMap(src + "/maps/worlds/office.yaml");
  EXPECT_EQ(map->sizeX(), 600);
  const fs::path folder = fs::temp_directory_path() / "not_a_map_output";
  fs::create_directories(folder);
  const std::string e = errorOf([&] { loadPriorMap(folder.string()); });
  EXPECT_NE(e.find("not a slamnav map output"), std::string::npos) << e;
  EXPECT_NE(errorOf([] { loadPriorMap("/nonexistent/map.yaml"); }).find("/nonexistent/map.yaml: map not found"),
            std::string::npos);
  const std::string junk = file("junk.yaml", "image: nothing.png\n");
  EXPECT_THROW(loadPriorMap(junk), common::InputError);
}
