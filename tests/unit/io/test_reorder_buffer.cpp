#include <gtest/gtest.h>

#include <vector>

#include "slamnav/io/ReorderBuffer.h"

using slamnav::io::ReorderBuffer;

TEST(ReorderBuffer, RestoresOrderWithinTheWindowAndFlagsLateItems) {
  ReorderBuffer<int> b(0.5);
  std::vector<int> out;
  const std::vector<std::pair<double, int>> in = {{1.0, 1}, {1.3, 3}, {1.2, 2}, {1.9, 5}, {1.6, 4}, {2.5, 6}};
  for (const auto& [t, v] : in) {
    b.push(t, v);
    while (auto x = b.popReady()) out.push_back(*x);
  }
  EXPECT_TRUE(b.isLate(1.0));   // 1.0 and more already left
  EXPECT_FALSE(b.isLate(2.4));
  while (auto x = b.popOldest()) out.push_back(*x);
  EXPECT_EQ(out, (std::vector<int>{1, 2, 3, 4, 5, 6}));
}

TEST(ReorderBuffer, EqualStampsKeepArrivalOrder) {
  ReorderBuffer<int> b(0.0);
  b.push(1.0, 1);
  b.push(1.0, 2);
  b.push(1.0, 3);
  EXPECT_EQ(*b.popOldest(), 1);
  EXPECT_EQ(*b.popOldest(), 2);
  EXPECT_EQ(*b.popOldest(), 3);
  EXPECT_TRUE(b.empty());
}
