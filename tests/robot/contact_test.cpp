#include "robot/contact.h"

#include <gtest/gtest.h>

namespace exsim {
namespace {

// 8 x 8 cells of 0.25 m (binary-exact), origin (0, 0); cell (2, 2) = [0.5, 0.75]^2 occupied.
TruthMap oneObstacle() {
  GridGeometry g;
  g.resolution = 0.25;
  g.width = 8;
  g.height = 8;
  TruthMap t(g, CellState::Free);
  t.at({2, 2}) = CellState::Occupied;
  return t;
}

TEST(Contact, SideOfACell) {
  const TruthMap t = oneObstacle();
  // Centre 0.25 m left of the cell's left side: touching at r = 0.25 is no overlap.
  EXPECT_FALSE(discOverlapsOccupied(t, {0.25, 0.625}, 0.24));
  EXPECT_FALSE(discOverlapsOccupied(t, {0.25, 0.625}, 0.25));
  EXPECT_TRUE(discOverlapsOccupied(t, {0.25, 0.625}, 0.2500001));
}

TEST(Contact, CornerOfACellIsExactNotTheBoundingBox) {
  const TruthMap t = oneObstacle();
  // The cell's corner (0.5, 0.5) is at sqrt(2) * 0.125 = 0.1768 m from (0.375, 0.375); the
  // disc's bounding box reaches into the cell well before the disc does.
  EXPECT_FALSE(discOverlapsOccupied(t, {0.375, 0.375}, 0.17));
  EXPECT_TRUE(discOverlapsOccupied(t, {0.375, 0.375}, 0.18));
  // Centre inside the occupied cell.
  EXPECT_TRUE(discOverlapsOccupied(t, {0.6, 0.6}, 0.01));
}

TEST(Contact, OutsideTheGridCountsAsOccupied) {
  const TruthMap t = oneObstacle();
  EXPECT_FALSE(discOverlapsOccupied(t, {1.5, 1.5}, 0.3));
  EXPECT_TRUE(discOverlapsOccupied(t, {0.2, 1.5}, 0.3));     // pokes out on the left
  EXPECT_TRUE(discOverlapsOccupied(t, {1.5, 1.9}, 0.15));    // and at the top (height 2 m)
  EXPECT_FALSE(discOverlapsOccupied(t, {1.5, 1.75}, 0.25));  // touching the top edge
  EXPECT_TRUE(discOverlapsOccupied(t, {-3.0, -3.0}, 0.1));   // wholly outside
}

TEST(Contact, FreeGridHasNoContact) {
  GridGeometry g;
  g.resolution = 0.01;
  g.origin_x = -1.0;
  g.origin_y = -1.0;
  g.width = 200;
  g.height = 200;
  TruthMap t(g, CellState::Free);
  EXPECT_FALSE(discOverlapsOccupied(t, {0.0, 0.0}, 0.35));
  t.at(g.toCell(0.345, 0.0)) = CellState::Occupied;  // cell [0.34, 0.35) x [0, 0.01)
  EXPECT_TRUE(discOverlapsOccupied(t, {0.0, 0.0}, 0.35));
  EXPECT_FALSE(discOverlapsOccupied(t, {-0.02, 0.0}, 0.35));
}

}  // namespace
}  // namespace exsim
