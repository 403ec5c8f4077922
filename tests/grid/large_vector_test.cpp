#include "grid/large_vector.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace exsim {
namespace {

// The huge-page hint must change nothing but the pages: sizes and values as assign() gives.
TEST(LargeVector, HoldsTheValuesAssignWouldGive) {
  // Small (no hint), one huge page, and several (the hint's aligned interior is used).
  for (const std::size_t n :
       {std::size_t{0}, std::size_t{5}, std::size_t{1} << 20, (std::size_t{5} << 20) + 3}) {
    const std::vector<std::uint32_t> v = largeVector<std::uint32_t>(n, 0xDEADBEEFu);
    ASSERT_EQ(v.size(), n);
    for (std::size_t i = 0; i < n; i += 4093) EXPECT_EQ(v[i], 0xDEADBEEFu) << i;
    if (n > 0) {
      EXPECT_EQ(v.back(), 0xDEADBEEFu);
    }
  }
  EXPECT_EQ(largeVector<std::uint8_t>(3), (std::vector<std::uint8_t>{0, 0, 0}));
}

TEST(LargeVector, AssignLargeReusesOrReplacesTheStorage) {
  std::vector<std::uint16_t> v(10, 7);
  const std::uint16_t* before = v.data();
  assignLarge(v, 4, std::uint16_t{9});  // fits: assign() in place
  EXPECT_EQ(v.data(), before);
  EXPECT_EQ(v, (std::vector<std::uint16_t>{9, 9, 9, 9}));
  const std::size_t big = std::size_t{3} << 20;
  assignLarge(v, big, std::uint16_t{2});  // grows: new storage, every value written
  ASSERT_EQ(v.size(), big);
  EXPECT_EQ(v.front(), 2);
  EXPECT_EQ(v[big / 2], 2);
  EXPECT_EQ(v.back(), 2);
}

// A hint on memory that is not a fresh mapping, or on nothing, is harmless.
TEST(LargeVector, AdviceOnAnyRangeIsHarmless) {
  std::vector<std::uint8_t> v(std::size_t{9} << 20, 1);
  adviseHugePages(v.data() + 1, v.size() - 1);
  adviseHugePages(nullptr, 1u << 30);
  adviseHugePages(v.data(), 0);
  EXPECT_EQ(v[v.size() / 3], 1);
}

}  // namespace
}  // namespace exsim
