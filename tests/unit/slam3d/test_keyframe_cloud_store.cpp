// KeyframeCloudStore: spilled keyframe clouds read back bit-equal, the memory
// bound holds (only the most recent clouds stay in memory), nothing is left
// in the spill directory, and a spill directory that cannot be written is a
// typed error naming it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>

#include "slamnav/common/Error.h"
#include "slamnav/slam3d/KeyframeCloudStore.h"

using slamnav::slam3d::KeyframeCloudStore;
namespace fs = std::filesystem;

namespace {
Eigen::Matrix3Xf randomCloud(std::mt19937& rng, int n) {
  std::uniform_real_distribution<float> u(-50.f, 50.f);
  Eigen::Matrix3Xf c(3, n);
  for (int i = 0; i < n; ++i) c.col(i) = Eigen::Vector3f(u(rng), u(rng), u(rng));
  return c;
}
std::string tmpDir(const std::string& name) {
  const char* t = std::getenv("TMPDIR");
  const fs::path d = fs::path(t ? t : "/tmp") / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}
}  // namespace

TEST(KeyframeCloudStore, SpilledCloudsReadBackEqualAndMemoryIsBounded) {
  const std::string dir = tmpDir("kf_store");
  std::mt19937 rng(7);
  std::vector<Eigen::Matrix3Xf> ref;
  KeyframeCloudStore store(4, dir);
  std::size_t total = 0;
  for (int k = 0; k < 40; ++k) {
    ref.push_back(randomCloud(rng, 500 + 37 * k));
    total += std::size_t(ref.back().cols());
    EXPECT_EQ(store.add(ref.back()), std::size_t(k));
    // Only the 4 most recent stay in memory.
    std::size_t recent = 0;
    for (int i = std::max(0, k - 3); i <= k; ++i) recent += std::size_t(ref[std::size_t(i)].cols());
    EXPECT_EQ(store.pointsInMemory(), recent);
  }
  EXPECT_EQ(store.totalPoints(), total);
  EXPECT_EQ(store.spilledBytes(), (total - store.pointsInMemory()) * 3 * sizeof(float));
  for (std::size_t k = 0; k < ref.size(); ++k) {  // bit-equal, spilled or not, in any order
    const std::size_t i = (k * 17) % ref.size();
    const Eigen::Matrix3Xf got = store.get(i);
    ASSERT_EQ(got.cols(), ref[i].cols());
    EXPECT_EQ(std::memcmp(got.data(), ref[i].data(), std::size_t(got.size()) * sizeof(float)), 0) << i;
  }
  // The spill file was unlinked at creation: the directory is empty.
  EXPECT_FALSE(store.spillPath().empty());
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(KeyframeCloudStore, ZeroKeepsEverythingInMemory) {
  std::mt19937 rng(3);
  KeyframeCloudStore store(0, "/nonexistent-dir-for-sure");
  for (int k = 0; k < 10; ++k) store.add(randomCloud(rng, 100));
  EXPECT_EQ(store.pointsInMemory(), 1000u);
  EXPECT_EQ(store.spilledBytes(), 0u);
  EXPECT_EQ(store.get(9).cols(), 100);
}

TEST(KeyframeCloudStore, UnwritableSpillDirectoryIsATypedError) {
  std::mt19937 rng(5);
  KeyframeCloudStore store(1, "/nonexistent-dir-for-sure");
  store.add(randomCloud(rng, 10));
  try {
    store.add(randomCloud(rng, 10));
    FAIL() << "expected an error";
  } catch (const slamnav::common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir-for-sure"), std::string::npos) << e.what();
  }
}
