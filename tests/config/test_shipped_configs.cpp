// Every configuration the project ships loads strictly with the loader of the
// command it is for (Cartographer's rule: a config test per shipped file).
// A new ini/*.ini without an entry in kLoaders fails here.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>

#include "slamnav/backend/OptimizeConfig.h"
#include "slamnav/config/Loader.h"
#include "slamnav/eval/EvalParams.h"
#include "slamnav/io/IngestParams.h"
#include "slamnav/live/LiveConfig.h"
#include "slamnav/navigation/NavigatorParams.h"
#include "slamnav/sim/Scenario.h"
#include "slamnav/sim3d/Scenario3D.h"
#include "slamnav/slam/MapConfig.h"

namespace fs = std::filesystem;
using namespace slamnav;

namespace {
using LoadFn = std::function<void(config::Loader&)>;

const std::map<std::string, LoadFn>& loaders() {
  static const std::map<std::string, LoadFn> m = {
      {"slam-2d.ini", [](config::Loader& l) { slam::loadMapConfig(l); }},
      {"lio-3d.ini", [](config::Loader& l) { slam::loadMapConfig(l); }},
      {"ingest.ini",
       [](config::Loader& l) {
         io::loadIngestParams(l);
         l.finish();
       }},
      {"eval.ini",
       [](config::Loader& l) {
         l.load<eval::EvalParams>("eval");
         l.finish();
       }},
      {"optimize.ini",
       [](config::Loader& l) { backend::loadOptimizeConfig(l); }},
      {"navigate.ini", [](config::Loader& l) { navigation::loadNavigatorConfig(l); }},
      // slamnav live: drivers built and their keys checked, no hardware needed (what --dry-run does).
      {"live-replay.ini", [](config::Loader& l) { live::loadLiveConfig(l); }},
      {"live-rplidar-odom.ini", [](config::Loader& l) { live::loadLiveConfig(l); }},
      {"live-hokuyo-xsens.ini", [](config::Loader& l) { live::loadLiveConfig(l); }},
      {"live-vlp16-xsens-gps.ini", [](config::Loader& l) { live::loadLiveConfig(l); }},
      {"live-sim-nav.ini", [](config::Loader& l) { live::loadLiveConfig(l); }},
  };
  return m;
}

std::vector<fs::path> filesIn(const std::string& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(std::string(SLAMNAV_SOURCE_DIR) + "/" + dir))
    if (e.path().extension() == ".ini") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

TEST(ShippedConfigs, EveryIniFileLoadsStrictly) {
  const auto files = filesIn("ini");
  ASSERT_FALSE(files.empty());
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    const auto it = loaders().find(f.filename().string());
    ASSERT_NE(it, loaders().end()) << f << " has no loader in tests/config (which command reads it?)";
    config::Loader loader(config::IniFile::load(f.string()));
    EXPECT_NO_THROW(it->second(loader));
    // Shipped files list every key: nothing the loader knows is left to a hidden default.
    for (const auto& sec : loader.effective().sections())
      for (const auto& e : sec.entries)
        EXPECT_TRUE(loader.ini().value(sec.name, e.key).has_value())
            << f.filename() << " lacks [" << sec.name << "] " << e.key;
  }
}

TEST(ShippedConfigs, EveryScenarioLoadsStrictly) {
  const auto files = filesIn("scenarios");
  EXPECT_GE(files.size(), 12u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    if (sim3d::isScenario3DFile(f.string()))  // 3d-*.ini: slamnav simulate's scenarios
      EXPECT_NO_THROW(sim3d::loadScenario3D(f.string()));
    else
      EXPECT_NO_THROW(sim::loadScenario(f.string(), SLAMNAV_MRPT_DATASETS));
  }
}

TEST(ShippedConfigs, AMisspeltKeyInAShippedFileWouldBeCaught) {
  config::Loader loader(config::IniFile::fromString("[graph]\nloop_kernal = huber\n", "mutated.ini"));
  try {
    slam::loadMapConfig(loader);
    FAIL() << "no error";
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'loop_kernel'"), std::string::npos) << e.what();
  }
}
