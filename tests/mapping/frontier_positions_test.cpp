#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <random>
#include <utility>

#include "mapping/knowledge_map.h"

namespace exsim {
namespace {

constexpr int kSide = FrontierPositions::kPageSide;

TEST(FrontierPositions, PageTakenForFirstCellGivenBackAfterLast) {
  FrontierPositions f;
  f.reset(3 * kSide + 5, 2 * kSide);  // 4 x 2 tiles, the last column cut by the border
  EXPECT_EQ(f.pagesInUse(), 0u);
  EXPECT_EQ(f.find(0, 0), nullptr);
  f.add(1, 2, 7);
  EXPECT_EQ(f.pagesInUse(), 1u);
  ASSERT_NE(f.find(1, 2), nullptr);
  EXPECT_EQ(*f.find(1, 2), 7u);
  // Same tile: no new page; another cell of the tile has a slot too.
  f.add(kSide - 1, kSide - 1, 9);
  EXPECT_EQ(f.pagesInUse(), 1u);
  EXPECT_NE(f.find(0, 0), nullptr);
  EXPECT_EQ(f.at(kSide - 1, kSide - 1), 9u);
  // Next tile (and the border tile): a page each.
  f.add(kSide, 0, 3);
  f.add(3 * kSide + 4, 2 * kSide - 1, 4);
  EXPECT_EQ(f.pagesInUse(), 3u);
  EXPECT_EQ(f.find(2 * kSide, 0), nullptr);
  f.at(kSide, 0) = 11;
  EXPECT_EQ(f.at(kSide, 0), 11u);
  // The first tile keeps its page until its last cell goes.
  f.remove(1, 2);
  EXPECT_EQ(f.pagesInUse(), 3u);
  EXPECT_EQ(f.at(kSide - 1, kSide - 1), 9u);
  f.remove(kSide - 1, kSide - 1);
  EXPECT_EQ(f.pagesInUse(), 2u);
  EXPECT_EQ(f.find(1, 2), nullptr);
  // A page given back is reused: no new allocation.
  const std::size_t allocated = f.pagesAllocated();
  f.add(kSide + 3, kSide + 3, 5);
  EXPECT_EQ(f.pagesInUse(), 3u);
  EXPECT_EQ(f.pagesAllocated(), allocated);
  EXPECT_EQ(f.at(kSide + 3, kSide + 3), 5u);
  EXPECT_EQ(f.at(kSide, 0), 11u);
  EXPECT_EQ(f.at(3 * kSide + 4, 2 * kSide - 1), 4u);
  f.reset(kSide, kSide);
  EXPECT_EQ(f.pagesInUse(), 0u);
  EXPECT_EQ(f.pagesAllocated(), 0u);
}

TEST(FrontierPositions, RandomAddRemoveMatchesAMapAndCopiesOwnTheirPages) {
  const int w = 5 * kSide + 3, h = 4 * kSide + 1;
  FrontierPositions f;
  f.reset(w, h);
  std::map<std::pair<int, int>, std::uint32_t> ref;
  std::mt19937_64 rng(19);
  for (int step = 0; step < 20000; ++step) {
    const int x = static_cast<int>(rng() % static_cast<std::uint64_t>(w));
    const int y = static_cast<int>(rng() % static_cast<std::uint64_t>(h));
    const auto it = ref.find({x, y});
    if (it == ref.end()) {
      const auto pos = static_cast<std::uint32_t>(step);
      f.add(x, y, pos);
      ref[{x, y}] = pos;
    } else {
      EXPECT_EQ(f.at(x, y), it->second);
      f.remove(x, y);
      ref.erase(it);
    }
  }
  std::map<std::pair<int, int>, int> tiles;
  for (const auto& [c, pos] : ref) {
    ++tiles[{c.first / kSide, c.second / kSide}];
    ASSERT_NE(f.find(c.first, c.second), nullptr);
    EXPECT_EQ(*f.find(c.first, c.second), pos);
  }
  EXPECT_EQ(f.pagesInUse(), tiles.size());
  // A copy reads the same and writes its own pages.
  FrontierPositions g = f;
  EXPECT_EQ(g.pagesInUse(), f.pagesInUse());
  for (const auto& [c, pos] : ref) {
    EXPECT_EQ(g.at(c.first, c.second), pos);
    g.at(c.first, c.second) = pos + 1;
    EXPECT_EQ(f.at(c.first, c.second), pos);
  }
  // Emptying the original gives back every page.
  for (const auto& [c, pos] : ref) f.remove(c.first, c.second);
  EXPECT_EQ(f.pagesInUse(), 0u);
  EXPECT_EQ(g.pagesInUse(), tiles.size());
}

}  // namespace
}  // namespace exsim
