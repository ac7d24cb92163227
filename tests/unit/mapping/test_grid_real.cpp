// Real scans: the first 200 ACES scans at their ground-truth poses make a
// grid whose beams end in occupied cells and cross free space, and every map
// file written reads back to the same content.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <mrpt/serialization/CArchive.h>
#include <opencv2/imgcodecs.hpp>

#include "CarmenScans.h"
#include "slamnav/mapping/GridMapBuilder.h"
#include "slamnav/mapping/GridMapFile.h"
#include "slamnav/mapping/GridMapStats.h"
#include "slamnav/mapping/MapOutputs.h"
#include "slamnav/mapping/PriorMap.h"
#include "slamnav/mapping/ScanAgreement.h"
#include "slamnav/mapping/SimpleMapFile.h"

using namespace slamnav;

namespace {
const std::string kData = SLAMNAV_SHARED_DATASETS;

class AcesMap : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scans_ = testdata::carmenScansAtGroundTruth(kData + "/carmen/aces.log.gz", kData + "/carmen/aces.gt.tum", 200);
    maps_ = mapping::buildMaps(scans_, {}, {});
    dir_ = (std::filesystem::temp_directory_path() / "slamnav_mapping_aces").string();
    std::filesystem::remove_all(dir_);
    mapping::MapOutputParams out;
    out.write_points_text = true;
    written_ = mapping::writeMapOutputs(dir_, scans_, maps_, out);
  }
  static std::vector<mapping::PosedScan> scans_;
  static mapping::MapProducts maps_;
  static std::string dir_;
  static std::vector<std::string> written_;

  // Map-frame point at `fraction` of beam i of scan s.
  static Eigen::Vector2d alongBeam(const mapping::PosedScan& s, std::size_t i, double fraction) {
    const double r = fraction * s.scan->getScanRange(i), a = s.scan->getScanAngle(i);
    const auto& S = s.scan->sensorPose;
    const common::Pose2 T_map_sensor = s.T_map_base * common::Pose2(S.x(), S.y(), S.yaw());
    return T_map_sensor * Eigen::Vector2d(r * std::cos(a), r * std::sin(a));
  }
};
std::vector<mapping::PosedScan> AcesMap::scans_;
mapping::MapProducts AcesMap::maps_;
std::string AcesMap::dir_;
std::vector<std::string> AcesMap::written_;
}  // namespace

TEST_F(AcesMap, BeamsEndInOccupiedCellsAndCrossFreeSpace) {
  ASSERT_EQ(scans_.size(), 200u);
  const auto a = mapping::scanAgreement(*maps_.grid, scans_, {3, 25.0});
  std::printf("ACES 200 scans at ground truth: %zu beams, %.1f %% end in an occupied cell, %.1f %% within one cell "
              "of one, %.1f %% free at mid-range\n",
              a.beams, 100 * a.endpoint_occupied, 100 * a.endpoint_near_occupied, 100 * a.midbeam_free);
  // MRPT's fixed-point ray tracing puts an endpoint in its cell or a neighbour,
  // and the ground truth itself is good to a few cm (datasets/README.md).
  EXPECT_GT(a.beams, 10000u);
  EXPECT_GT(a.endpoint_occupied, 0.78);
  EXPECT_GT(a.endpoint_near_occupied, 0.96);
  EXPECT_GT(a.midbeam_free, 0.98);
  const auto st = mapping::gridMapStats(*maps_.grid);
  EXPECT_GT(st.free, 5 * st.occupied);  // corridors: far more free than wall cells
  EXPECT_GT(st.knownAreaM2(), 200.0);
}

TEST_F(AcesMap, DriftingOdometryPosesGiveABlurredMap) {
  const auto odom = testdata::carmenScansAtGroundTruth(kData + "/carmen/aces.log.gz", kData + "/carmen/aces.gt.tum",
                                                       200, /*at_odometry=*/true);
  const auto grid = mapping::buildGridMap(odom, {});
  const auto a = mapping::scanAgreement(*grid, odom, {3, 25.0});
  const auto good = mapping::scanAgreement(*maps_.grid, scans_, {3, 25.0});
  std::printf("ACES 200 scans at odometry: %.1f %% end in an occupied cell, %.1f %% within one cell\n",
              100 * a.endpoint_occupied, 100 * a.endpoint_near_occupied);
  const auto so = mapping::gridMapStats(*grid), sg = mapping::gridMapStats(*maps_.grid);
  std::printf("occupied cells: odometry %zu, ground truth %zu\n", so.occupied, sg.occupied);
  // Doubled, blurred walls: fewer endpoints exactly on a wall, more wall cells.
  EXPECT_LT(a.endpoint_occupied, good.endpoint_occupied - 0.05);
  EXPECT_GT(double(so.occupied), 1.1 * double(sg.occupied));
}

TEST_F(AcesMap, GridmapFileReadsBackIdentical) {
  const auto back = mapping::loadPriorMap(dir_ + "/map.gridmap.gz");
  const auto& g = *maps_.grid;
  EXPECT_EQ(back->getSizeX(), g.getSizeX());
  EXPECT_EQ(back->getSizeY(), g.getSizeY());
  EXPECT_FLOAT_EQ(back->getXMin(), g.getXMin());
  EXPECT_FLOAT_EQ(back->getYMin(), g.getYMin());
  EXPECT_FLOAT_EQ(back->getResolution(), g.getResolution());
  EXPECT_TRUE(back->getRawMap() == g.getRawMap());
  EXPECT_EQ(back->likelihoodOptions.likelihoodMethod, g.likelihoodOptions.likelihoodMethod);
}

TEST_F(AcesMap, RosMapHasFlippedRowsAndTheRightOrigin) {
  const auto& g = *maps_.grid;
  const cv::Mat img = cv::imread(dir_ + "/map.png", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(img.type(), CV_8UC1);
  ASSERT_EQ(img.cols, int(g.getSizeX()));
  ASSERT_EQ(img.rows, int(g.getSizeY()));
  // The ROS metric position of pixel (row, col) centre is
  // origin + ((col + 0.5) * res, (rows - row - 0.5) * res); it must be the same cell.
  std::ifstream yaml(dir_ + "/map.yaml");
  std::string text((std::istreambuf_iterator<char>(yaml)), {});
  EXPECT_NE(text.find("image: map.png"), std::string::npos) << text;
  EXPECT_NE(text.find("negate: 0"), std::string::npos) << text;
  const auto back = mapping::loadPriorMap(dir_ + "/map.yaml");
  EXPECT_NEAR(back->getXMin(), g.getXMin(), 1e-4);
  EXPECT_NEAR(back->getYMin(), g.getYMin(), 1e-4);
  EXPECT_FLOAT_EQ(back->getResolution(), g.getResolution());
  std::size_t checked = 0, agree = 0;
  for (const auto& s : scans_) {
    for (std::size_t i = 0; i < s.scan->getScanSize(); i += 7) {
      if (!s.scan->getScanRangeValidity(i)) continue;
      const Eigen::Vector2d p = alongBeam(s, i, 1.0);
      const int cx = g.x2idx(p.x()), cy = g.y2idx(p.y());
      const uchar px = img.at<uchar>(img.rows - 1 - cy, cx);
      const auto cls = mapping::classifyCell(g.getCell(cx, cy));
      const uchar expected = cls == mapping::CellClass::Occupied ? 0 : cls == mapping::CellClass::Free ? 254 : 205;
      ++checked;
      agree += px == expected;
      EXPECT_EQ(mapping::classifyCell(back->getPos(float(p.x()), float(p.y()))), cls);
    }
  }
  EXPECT_GT(checked, 1000u);
  EXPECT_EQ(agree, checked);
}

TEST_F(AcesMap, MrptReadsOurRosMapTheSameWay) {
  mrpt::maps::COccupancyGridMap2D mrpt_grid;
  ASSERT_TRUE(mrpt_grid.loadFromROSMapServerYAML(dir_ + "/map.yaml"));
  const auto& g = *maps_.grid;
  EXPECT_EQ(mrpt_grid.getSizeX(), g.getSizeX());
  EXPECT_NEAR(mrpt_grid.getYMin(), g.getYMin(), 1e-3);
  std::size_t same = 0, n = 0;
  for (unsigned cy = 0; cy < g.getSizeY(); cy += 3)
    for (unsigned cx = 0; cx < g.getSizeX(); cx += 3) {
      const auto ours = mapping::classifyCell(g.getCell(int(cx), int(cy)));
      if (ours == mapping::CellClass::Unknown) continue;
      ++n;
      same += (ours == mapping::CellClass::Occupied) == (mrpt_grid.getCell(int(cx), int(cy)) < 0.5);
    }
  EXPECT_GT(n, 1000u);
  EXPECT_GT(double(same) / n, 0.99);
}

TEST_F(AcesMap, SimplemapSceneAndPointsReadBack) {
  const auto keyframes = mapping::readSimpleMap(dir_ + "/map.simplemap");
  ASSERT_EQ(keyframes.size(), scans_.size());
  EXPECT_NEAR(keyframes[123].T_map_base.x, scans_[123].T_map_base.x, 1e-9);
  EXPECT_NEAR(keyframes[123].T_map_base.yaw, scans_[123].T_map_base.yaw, 1e-9);
  EXPECT_FLOAT_EQ(keyframes[123].scan->getScanRange(90), scans_[123].scan->getScanRange(90));

  mrpt::opengl::COpenGLScene scene;
  ASSERT_TRUE(scene.loadFromFile(dir_ + "/scene.3Dscene"));
  EXPECT_TRUE(scene.getByName("grid_map"));
  EXPECT_TRUE(scene.getByName("point_map"));
  EXPECT_TRUE(scene.getByName("trajectory"));

  std::ifstream ply(dir_ + "/map_points.ply");
  std::string line;
  std::size_t vertices = 0, lines_after_header = 0;
  bool header = true;
  while (std::getline(ply, line)) {
    if (header && line.rfind("element vertex ", 0) == 0) vertices = std::stoul(line.substr(15));
    if (!header) ++lines_after_header;
    if (line == "end_header") header = false;
  }
  EXPECT_EQ(vertices, maps_.points->size());
  EXPECT_EQ(lines_after_header, vertices);
  EXPECT_GT(vertices, 10000u);
  EXPECT_EQ(written_.size(), 7u);
}

// map.gridmap.gz and scene.3Dscene are written with zlib's RLE strategy by our
// own gzip writer: MRPT's own readers (CFileGZInputStream + its archive, as
// its viewers open them; COpenGLScene::loadFromFile) get the same map back,
// cell for cell, and the scene's textured grid with its pixels.
TEST_F(AcesMap, MrptReadsOurGzipOutputsCellForCell) {
  mrpt::io::CFileGZInputStream in;
  ASSERT_TRUE(in.open(dir_ + "/map.gridmap.gz"));
  auto obj = mrpt::serialization::archiveFrom(in).ReadObject();
  auto back = std::dynamic_pointer_cast<mrpt::maps::COccupancyGridMap2D>(obj);
  ASSERT_TRUE(back);
  const auto& g = *maps_.grid;
  ASSERT_EQ(back->getSizeX(), g.getSizeX());
  ASSERT_EQ(back->getSizeY(), g.getSizeY());
  EXPECT_EQ(back->getXMin(), g.getXMin());
  EXPECT_EQ(back->getYMin(), g.getYMin());
  std::size_t known = 0;
  for (unsigned cy = 0; cy < g.getSizeY(); ++cy)
    for (unsigned cx = 0; cx < g.getSizeX(); ++cx) {
      ASSERT_EQ(back->getCell(int(cx), int(cy)), g.getCell(int(cx), int(cy))) << cx << "," << cy;
      known += g.getCell(int(cx), int(cy)) != 0.5f;
    }
  EXPECT_GT(known, 10000u);

  mrpt::opengl::COpenGLScene scene;
  ASSERT_TRUE(scene.loadFromFile(dir_ + "/scene.3Dscene"));
  auto grid_obj = scene.getByClass<mrpt::opengl::CSetOfObjects>();
  ASSERT_TRUE(grid_obj);
  EXPECT_GT(grid_obj->size(), 0u);
}
