// The localizer on a real SLAM-made grid map (maps/intel_slamnav.yaml, made by
// `slamnav map` from the Intel lab log) with scans simulated in that map:
// tracking within bounds under drifting odometry, lost detection after a
// kidnapping and global relocalization, confidence on a wrong map, typed
// relocalization failures.
#include <gtest/gtest.h>

#include <mrpt/obs/CObservation2DRangeScan.h>

#include <random>

#include "slamnav/common/Error.h"
#include "slamnav/navigation/Localizer.h"
#include "slamnav/navigation/MatchConfidence.h"
#include "slamnav/odometry/ScanConversion.h"
#include "slamnav/odometry/ScanPreprocessor.h"
#include "slamnav/planning/MrptGridAdapter.h"
#include "slamnav/sim/Lidar.h"
#include "slamnav/sim/WorldMap.h"

using namespace slamnav;
using common::Pose2;

namespace {

const sim::WorldMap& intel() {
  static const sim::WorldMap w = sim::WorldMap::load(std::string(SLAMNAV_SOURCE_DIR) + "/maps/intel_slamnav.yaml");
  return w;
}
const sim::WorldMap& office() {
  static const sim::WorldMap w = sim::WorldMap::load(std::string(SLAMNAV_SOURCE_DIR) + "/maps/office_maze_400.yaml");
  return w;
}
std::shared_ptr<const navigation::LocalizationMap> localizationMap(const sim::WorldMap& w,
                                                                    const navigation::LocalizerParams& p = {}) {
  return std::make_shared<const navigation::LocalizationMap>(planning::fromMrpt(w.grid()), p);
}

// A 271-beam 270 deg scan with 1 cm noise, decimated as the localizer's simulator adapter does.
odometry::Points2 scanAt(const sim::WorldMap& w, const Pose2& T_world_base, std::uint32_t seed = 2) {
  sim::LidarParams lp;
  lp.seed = seed;
  sim::Lidar lidar(lp);
  const auto obs = lidar.scan(w, T_world_base, {}, 1.7e9);
  const navigation::LocalizerParams p;
  odometry::PreprocessParams pp;
  pp.min_range_m = p.scan_min_range_m, pp.max_range_m = p.scan_max_range_m, pp.voxel_size_m = p.scan_voxel_m;
  return odometry::preprocessScan(odometry::toPolarScan(*obs), pp);
}

double distance(const Pose2& a, const Pose2& b) { return (a.translation() - b.translation()).norm(); }
double yawDeg(const Pose2& a, const Pose2& b) { return std::abs(common::wrapAngle(a.yaw - b.yaw)) * 180 / M_PI; }

// Ground truth along the bottom corridor and up the east one; odometry drifts
// (2 % of distance, 1 deg/m, a 3 % yaw scale error).
struct Drive {
  std::vector<Pose2> truth, odometry;
};
Drive corridorDrive() {
  Drive d;
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0, 1);
  Pose2 T(-5, -18.8, 0), odo = T;
  const auto step = [&](double v, double w) {
    const Pose2 inc(v, 0, w);
    T = T * inc;
    const Pose2 noisy(v * (1 + 0.02 * n(rng)), 0.02 * v * n(rng), w * 1.03 + v * 0.017 * n(rng));
    odo = odo * noisy;
    d.truth.push_back(T), d.odometry.push_back(odo);
  };
  for (int i = 0; i < 182; ++i) step(0.1, 0);               // east to x ~ 13.2
  for (int i = 0; i < 16; ++i) step(0.0, M_PI / 32);         // turn left 90 deg
  for (int i = 0; i < 80; ++i) step(0.1, 0);                // north 8 m
  return d;
}

}  // namespace

TEST(Localizer, TracksOnSlamMadeMapWithDriftingOdometry) {
  const navigation::LocalizerParams p;
  navigation::Localizer loc(localizationMap(intel(), p), p);
  const Drive d = corridorDrive();
  loc.setPose(d.truth.front(), d.odometry.front());
  double max_err = 0, max_yaw = 0, odo_err = 0, conf_sum = 0;
  int tracking = 0;
  for (std::size_t i = 1; i < d.truth.size(); ++i) {
    const auto e = loc.update(double(i) * 0.1, d.odometry[i], scanAt(intel(), d.truth[i], std::uint32_t(i)));
    max_err = std::max(max_err, distance(e.T_map_base, d.truth[i]));
    max_yaw = std::max(max_yaw, yawDeg(e.T_map_base, d.truth[i]));
    conf_sum += e.confidence;
    tracking += e.state == navigation::LocalizationState::Tracking;
    EXPECT_FALSE(e.became_lost) << "scan " << i;
  }
  // The odometry alone ends far off; the localizer stays within a few cm.
  odo_err = distance(d.truth.front() * common::between(d.odometry.front(), d.odometry.back()), d.truth.back());
  const double n = double(d.truth.size() - 1);
  EXPECT_GT(odo_err, 0.3);
  EXPECT_LT(max_err, 0.10);
  EXPECT_LT(max_yaw, 2.0);
  EXPECT_GT(conf_sum / n, 0.7);
  EXPECT_GT(tracking / n, 0.95);
}

TEST(Localizer, DetectsKidnappingAndRelocalizes) {
  const navigation::LocalizerParams p;
  navigation::Localizer loc(localizationMap(intel(), p), p);
  const Drive d = corridorDrive();
  loc.setPose(d.truth.front(), d.odometry.front());
  for (std::size_t i = 1; i <= 20; ++i) loc.update(double(i) * 0.1, d.odometry[i], scanAt(intel(), d.truth[i]));
  ASSERT_EQ(loc.last().state, navigation::LocalizationState::Tracking);
  // Carried to the west wing, facing north; the odometry sees nothing.
  const Pose2 kidnapped(-6.5, -6, M_PI / 2);
  int lost_at = -1, relocalized_at = -1;
  navigation::LocalizationEstimate e;
  for (int k = 1; k <= 15 && relocalized_at < 0; ++k) {
    e = loc.update(2.0 + k * 0.1, d.odometry[20], scanAt(intel(), kidnapped, std::uint32_t(k)));
    if (e.became_lost) lost_at = k;
    if (e.relocalized) relocalized_at = k;
  }
  EXPECT_GT(lost_at, 0);
  EXPECT_LE(lost_at, p.lost_after_scans);  // lost_after_scans bad scans, not more
  ASSERT_EQ(relocalized_at, lost_at);      // relocalized in the same update
  EXPECT_LT(distance(e.T_map_base, kidnapped), 0.1);
  EXPECT_LT(yawDeg(e.T_map_base, kidnapped), 2.0);
  EXPECT_EQ(e.state, navigation::LocalizationState::Tracking);
  ASSERT_TRUE(e.relocalization);
  EXPECT_GT(e.relocalization->tiles, 10u);
  // And keeps tracking from there.
  const auto next = loc.update(4.0, d.odometry[20] * Pose2(0.1, 0, 0), scanAt(intel(), kidnapped * Pose2(0.1, 0, 0)));
  EXPECT_EQ(next.state, navigation::LocalizationState::Tracking);
  EXPECT_LT(distance(next.T_map_base, kidnapped * Pose2(0.1, 0, 0)), 0.1);
}

TEST(Localizer, UnknownStartIsFoundByGlobalRelocalization) {
  const navigation::LocalizerParams p;
  navigation::Localizer loc(localizationMap(intel(), p), p);
  loc.setUnknown(Pose2(0, 0, 0));
  const Pose2 truth(13.25, -10, -M_PI / 2);
  const auto e = loc.update(0.0, Pose2(0, 0, 0), scanAt(intel(), truth));
  ASSERT_TRUE(e.relocalized) << (e.relocalization ? toString(e.relocalization->status) : "no attempt");
  EXPECT_LT(distance(e.T_map_base, truth), 0.1);
  EXPECT_LT(yawDeg(e.T_map_base, truth), 2.0);
  EXPECT_GT(e.relocalization->hypotheses.front().fit_quality, p.reloc_min_confidence);
}

TEST(Localizer, ConfidenceFallsOnAWrongMapAndEndsLost) {
  const navigation::LocalizerParams p;
  // Right map: high confidence at the true pose.
  navigation::Localizer right(localizationMap(intel(), p), p);
  const Pose2 truth(0, -18.8, 0);
  right.setPose(truth, Pose2());
  const auto good = right.update(0, Pose2(), scanAt(intel(), truth));
  EXPECT_GT(good.fit_quality, 0.9);
  EXPECT_GT(good.confidence, 0.5);
  // Scans of the office maze matched against the Intel map at the same coordinates.
  navigation::Localizer wrong(localizationMap(intel(), p), p);
  wrong.setPose(truth, Pose2());
  const Pose2 in_office(1.5, 1.5, 0.3);
  double worst_fit = 1, best_confidence = 0;
  bool lost = false;
  for (int k = 0; k < p.lost_after_scans; ++k) {
    const auto e = wrong.update(k * 0.1, Pose2(), scanAt(office(), in_office, std::uint32_t(k)));
    if (e.became_lost) lost = true;
    if (lost) break;
    worst_fit = std::min(worst_fit, e.fit_quality);
    best_confidence = std::max(best_confidence, e.confidence);
  }
  EXPECT_LT(worst_fit, p.lost_below);
  EXPECT_LT(best_confidence, 0.5 * good.confidence);
  EXPECT_TRUE(lost);
  EXPECT_FALSE(wrong.last().valid());
}

TEST(Localizer, RelocalizationFailuresAreTyped) {
  const navigation::LocalizerParams p;
  const auto map = localizationMap(intel(), p);
  // Nothing to match.
  EXPECT_EQ(navigation::relocalize({}, *map, p).status, navigation::RelocalizationStatus::TooFewPoints);
  // A place that is not on this map (an office maze room) is not confirmed.
  const auto r = navigation::relocalize(scanAt(office(), Pose2(1.5, 1.5, 0.3)), *map, p);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.status == navigation::RelocalizationStatus::NoCandidate ||
              r.status == navigation::RelocalizationStatus::VerificationFailed ||
              r.status == navigation::RelocalizationStatus::Ambiguous)
      << toString(r.status);
  // The localizer stays lost and says why.
  navigation::Localizer loc(map, p);
  loc.setUnknown(Pose2());
  const auto e = loc.update(0, Pose2(), scanAt(office(), Pose2(1.5, 1.5, 0.3)));
  EXPECT_FALSE(e.valid());
  ASSERT_TRUE(e.relocalization);
  EXPECT_FALSE(e.relocalization->ok());
  // The next attempt waits for reloc_period_s.
  EXPECT_FALSE(loc.update(0.5, Pose2(), scanAt(office(), Pose2(1.5, 1.5, 0.3))).relocalization);
}

TEST(Localizer, MapWithoutObstaclesIsATypedInputError) {
  planning::GridGeometry g;
  g.width = g.height = 50;
  const planning::OccupancyGrid empty(g, planning::OccupancyGrid::kFree);
  EXPECT_THROW(navigation::LocalizationMap(empty, navigation::LocalizerParams{}), common::InputError);
}

// The shipped relocalization keeps several distinct poses per tile (one per
// heading sector, the best reloc_per_tile of them) before ICP verification:
// on the real map it finds the true pose from poses far apart, as the
// one-per-tile search does, searching every sector (more branch-and-bound
// nodes, same tiles). (Measured: it verifies fewer distinct places, since a
// good tile's runners-up take verification slots; bench_relocalization.)
TEST(Localizer, MultiCandidateRelocalizationOnTheRealMap) {
  navigation::LocalizerParams multi;
  multi.reloc_heading_sectors = 4;
  multi.reloc_per_tile = 3;
  navigation::LocalizerParams single = multi;
  single.reloc_heading_sectors = 1;
  single.reloc_per_tile = 1;
  const auto map = localizationMap(intel(), multi);
  for (const Pose2& truth : {Pose2(13.25, -10, -M_PI / 2), Pose2(6.67, -1.67, -0.80)}) {
    const auto scan = scanAt(intel(), truth);
    const auto m = navigation::relocalize(scan, *map, multi);
    const auto s = navigation::relocalize(scan, *map, single);
    ASSERT_TRUE(m.ok()) << toString(m.status) << " at " << truth.x << " " << truth.y;
    EXPECT_LT(distance(m.T_map_base, truth), 0.2);
    EXPECT_LT(yawDeg(m.T_map_base, truth), 3.0);
    ASSERT_TRUE(s.ok());
    EXPECT_LT(distance(m.T_map_base, s.T_map_base), 0.05);  // the same answer
    EXPECT_GT(m.nodes, s.nodes);
    EXPECT_EQ(m.tiles, s.tiles);
  }
}
