// The flat voxel index agrees with std::unordered_map under random inserts and
// erases (backward-shift deletion keeps every remaining key findable), across growth.
#include <gtest/gtest.h>

#include <random>
#include <unordered_map>

#include "slamnav/odometry3d/Target3D.h"
#include "slamnav/odometry3d/VoxelSlotTable.h"

namespace slamnav::odometry3d {
namespace {

TEST(VoxelSlotTable, AgreesWithUnorderedMapUnderRandomInsertsAndErases) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> coord(-12, 12);  // a small box: many collisions and long probe runs
  VoxelSlotTable table;
  std::unordered_map<VoxelKey, std::uint32_t, VoxelKeyHash> reference;
  for (std::uint32_t step = 0; step < 200000; ++step) {
    const VoxelKey k{coord(rng), coord(rng), coord(rng) / 4};
    const bool present = reference.count(k) != 0;
    if (present && (rng() % 3 == 0)) {
      table.erase(k);
      reference.erase(k);
    } else if (!present) {
      table.insert(k, step);
      reference.emplace(k, step);
    }
    if (step % 1000 == 0) {
      ASSERT_EQ(table.size(), reference.size());
      for (const auto& [key, slot] : reference) ASSERT_EQ(table.find(key), slot);
    }
  }
  for (int x = -13; x <= 13; ++x)
    for (int y = -13; y <= 13; ++y)
      for (int z = -4; z <= 4; ++z) {
        const VoxelKey k{x, y, z};
        const auto it = reference.find(k);
        EXPECT_EQ(table.find(k), it == reference.end() ? VoxelSlotTable::kNone : it->second);
      }
  table.erase(VoxelKey{1000, 1000, 1000});  // absent: no-op
  EXPECT_EQ(table.size(), reference.size());
}

TEST(VoxelSlotTable, EmptyTableFindsNothing) {
  VoxelSlotTable table;
  EXPECT_EQ(table.find(VoxelKey{0, 0, 0}), VoxelSlotTable::kNone);
  table.erase(VoxelKey{0, 0, 0});
  EXPECT_EQ(table.size(), 0u);
}

}  // namespace
}  // namespace slamnav::odometry3d
