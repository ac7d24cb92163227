// Prior maps: ROS map_server YAML variants and typed errors naming file and key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "slamnav/common/Error.h"
#include "slamnav/mapping/GridMapBuilder.h"
#include "slamnav/mapping/GridMapFile.h"
#include "slamnav/mapping/GridMapStats.h"
#include "slamnav/mapping/PriorMap.h"
#include "slamnav/mapping/SimpleMapFile.h"

using namespace slamnav;

namespace {
std::string dir() {
  static const std::string d = [] {
    const auto p = std::filesystem::temp_directory_path() / "slamnav_prior_map";
    std::filesystem::remove_all(p);
    std::filesystem::create_directories(p);
    // 4 x 3 image: top row occupied, middle unknown, bottom free; one mid-grey pixel.
    cv::Mat img(3, 4, CV_8UC1);
    img.row(0).setTo(0);
    img.row(1).setTo(205);
    img.row(2).setTo(254);
    img.at<uchar>(1, 3) = 128;
    cv::imwrite((p / "m.png").string(), img);
    return p.string();
  }();
  return d;
}

std::string writeYaml(const std::string& name, const std::string& text) {
  const std::string path = dir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string errorOf(const std::string& path) {
  try {
    mapping::loadPriorMap(path);
  } catch (const common::InputError& e) {
    return e.what();
  }
  return "";
}

const char* kGood = "image: m.png\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\n"
                    "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
}  // namespace

TEST(PriorMap, RosYamlGeometryAndRowFlip) {
  const auto g = mapping::loadPriorMap(writeYaml("good.yaml", kGood));
  ASSERT_EQ(g->getSizeX(), 4u);
  ASSERT_EQ(g->getSizeY(), 3u);
  EXPECT_NEAR(g->getXMin(), -1.0, 1e-6);
  EXPECT_NEAR(g->getYMin(), 2.0, 1e-6);
  EXPECT_NEAR(g->getYMax(), 3.5, 1e-6);
  // Image row 0 (top) is the largest y.
  EXPECT_LT(g->getPos(-0.75f, 3.25f), 0.1);  // occupied
  EXPECT_GT(g->getPos(-0.75f, 2.25f), 0.9);  // free
  EXPECT_NEAR(g->getPos(-0.75f, 2.75f), 0.5, 0.02);  // unknown
  EXPECT_NEAR(g->getPos(0.75f, 2.75f), 0.5, 0.02);   // 128 is unknown in trinary mode
}

TEST(PriorMap, OriginOffTheResolutionLatticeIsResampledNotShifted) {
  // MRPT snaps grid bounds to multiples of the resolution; every image pixel
  // centre must still land in a cell of the pixel's class.
  std::string y = kGood;
  y.replace(y.find("origin: [-1.0, 2.0, 0.0]"), 24, "origin: [-1.03, 2.01, 0.0]");
  const auto g = mapping::loadPriorMap(writeYaml("offset.yaml", y));
  EXPECT_LE(g->getXMin(), -1.03 + 1e-6);
  EXPECT_GT(g->getXMin(), -1.03 - 0.5);
  EXPECT_GE(g->getYMax(), 2.01 + 1.5 - 1e-6);
  const cv::Mat img = cv::imread(dir() + "/m.png", cv::IMREAD_GRAYSCALE);
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 4; ++col) {
      const float x = float(-1.03 + (col + 0.5) * 0.5), yy = float(2.01 + (3 - row - 0.5) * 0.5);
      const uchar px = img.at<uchar>(row, col);
      const float p = g->getPos(x, yy);
      const float expected = px == 0 ? 0.0f : px == 254 ? 1.0f : 0.5f;
      EXPECT_NEAR(p, expected, 0.1) << row << "," << col;
    }
}

TEST(PriorMap, ScaleModeAndNegate) {
  const auto scale = mapping::loadPriorMap(writeYaml("scale.yaml", std::string(kGood) + "mode: scale\n"));
  const double p = scale->getPos(0.75f, 2.75f);  // pixel 128: occ 0.498
  EXPECT_NEAR(p, 1.0 - (127.0 / 255 - 0.196) / (0.65 - 0.196), 0.02);
  std::string neg = kGood;
  neg.replace(neg.find("negate: 0"), 9, "negate: 1");
  const auto n = mapping::loadPriorMap(writeYaml("neg.yaml", neg));
  EXPECT_GT(n->getPos(-0.75f, 3.25f), 0.9);  // black is free when negated
  EXPECT_LT(n->getPos(-0.75f, 2.25f), 0.1);
}

TEST(PriorMap, ErrorsNameFileAndKey) {
  auto replaced = [](const std::string& from, const std::string& to) {
    std::string s = kGood;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  std::string e = errorOf(writeYaml("a.yaml", replaced("resolution: 0.5", "resolution: fine")));
  EXPECT_NE(e.find("a.yaml: line 2: key 'resolution': expected a number"), std::string::npos) << e;
  e = errorOf(writeYaml("b.yaml", replaced("origin: [-1.0, 2.0, 0.0]", "origin: [1, 2]")));
  EXPECT_NE(e.find("b.yaml: line 3: key 'origin'"), std::string::npos) << e;
  e = errorOf(writeYaml("c.yaml", replaced("0.0]", "0.3]")));
  EXPECT_NE(e.find("key 'origin': a rotated map"), std::string::npos) << e;
  e = errorOf(writeYaml("d.yaml", replaced("image: m.png", "image: missing.png")));
  EXPECT_NE(e.find("d.yaml: key 'image': cannot read"), std::string::npos) << e;
  e = errorOf(writeYaml("e.yaml", replaced("resolution: 0.5\n", "")));
  EXPECT_NE(e.find("key 'resolution': missing"), std::string::npos) << e;
  e = errorOf(writeYaml("f.yaml", std::string(kGood) + "resolutoin: 1\n"));
  EXPECT_NE(e.find("line 7: key 'resolutoin': unknown key"), std::string::npos) << e;
  e = errorOf(dir() + "/map.bmp");
  EXPECT_NE(e.find("unknown map format"), std::string::npos) << e;
  e = errorOf(dir() + "/nope.gridmap.gz");
  EXPECT_NE(e.find("nope.gridmap.gz: cannot open"), std::string::npos) << e;
  std::ofstream(dir() + "/junk.gridmap") << "this is not a grid map";
  e = errorOf(dir() + "/junk.gridmap");
  EXPECT_NE(e.find("junk.gridmap: not a serialised MRPT grid map"), std::string::npos) << e;
}

TEST(PriorMap, GridmapWriteIsAtomicAndPlainGridmapLoads) {
  mrpt::maps::COccupancyGridMap2D g(-2, 2, -1, 1, 0.1f);
  g.setCell(3, 4, 0.1f);
  const std::string path = dir() + "/tiny.gridmap";
  mapping::writeGridMapFile(path, g);
  for (const auto& f : std::filesystem::directory_iterator(dir()))
    EXPECT_EQ(f.path().string().find(".tmp"), std::string::npos) << f.path();
  const auto back = mapping::loadPriorMap(path);
  EXPECT_NEAR(back->getCell(3, 4), 0.1, 0.01);
  EXPECT_EQ(back->getSizeX(), g.getSizeX());
}

TEST(PriorMap, ReadsMrptShippedMaps) {
  const std::string d = SLAMNAV_MRPT_DATASETS;
  const auto malaga = mapping::loadPriorMap(d + "/2006-MalagaCampus.gridmap.gz");
  const auto st = mapping::gridMapStats(*malaga);
  std::printf("MalagaCampus gridmap: %zu x %zu at %.3f m, %zu occupied, %zu free\n", st.size_x, st.size_y,
              st.resolution_m, st.occupied, st.free);
  EXPECT_GT(st.size_x * st.size_y, 100000u);
  EXPECT_GT(st.occupied, 1000u);
  EXPECT_GT(st.free, st.occupied);

  // MRPT's own keyframe map: read its scans and rebuild a grid from them.
  const auto keyframes = mapping::readSimpleMap(d + "/localization_demo.simplemap.gz");
  ASSERT_GT(keyframes.size(), 10u);
  const auto grid = mapping::buildGridMap(keyframes, {});
  EXPECT_GT(mapping::gridMapStats(*grid).occupied, 500u);
}

TEST(PriorMap, ReadsPgmAndColourImagesLikeMapServer) {
  cv::Mat grey(2, 2, CV_8UC1, cv::Scalar(254));
  grey.at<uchar>(0, 0) = 0;
  cv::imwrite(dir() + "/m.pgm", grey);
  std::string y = kGood;
  y.replace(y.find("image: m.png"), 12, "image: \"m.pgm\"");
  const auto g = mapping::loadPriorMap(writeYaml("pgm.yaml", y));
  EXPECT_EQ(g->getSizeX(), 2u);
  EXPECT_LT(g->getCell(0, 1), 0.1);  // top-left pixel = top row = largest y
  EXPECT_GT(g->getCell(1, 0), 0.9);
  cv::Mat colour(2, 2, CV_8UC3, cv::Scalar(254, 254, 254));
  colour.at<cv::Vec3b>(0, 0) = cv::Vec3b(0, 0, 0);
  cv::imwrite(dir() + "/c.png", colour);
  y = kGood;
  y.replace(y.find("image: m.png"), 12, "image: " + dir() + "/c.png");  // absolute path
  const auto c = mapping::loadPriorMap(writeYaml("colour.yaml", y));
  EXPECT_LT(c->getCell(0, 1), 0.1);
  EXPECT_GT(c->getCell(1, 1), 0.9);
}
