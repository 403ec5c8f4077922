#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "grid/grid.h"
#include "grid/parameter.h"
#include "mapping/passage_map.h"
#include "sensor/scanner.h"

namespace exsim {

/// The position of each candidate frontier cell in KnowledgeMap's candidate list (which cells
/// are frontier cells is the passage byte's kFrontier bit), in a page per tile of kPageSide x
/// kPageSide cells that holds candidates: a page is taken when a tile gets its first
/// candidate and given back when it loses its last. A position for every cell took 4 bytes a
/// cell; only a part of the tiles hold candidates at a time (docs/memory.md).
class FrontierPositions {
 public:
  static constexpr int kPageShift = 4;
  static constexpr int kPageSide = 1 << kPageShift;
  FrontierPositions() = default;
  // A copy has pages of its own.
  FrontierPositions(const FrontierPositions& o) { *this = o; }
  FrontierPositions& operator=(const FrontierPositions& o);
  FrontierPositions(FrontierPositions&&) = default;
  FrontierPositions& operator=(FrontierPositions&&) = default;
  // No frontier cell on a width x height grid.
  void reset(int width, int height);
  // The position of frontier cell (x, y), whose tile has a page.
  std::uint32_t& at(int x, int y) { return page(x, y)[offset(x, y)]; }
  std::uint32_t at(int x, int y) const { return page(x, y)[offset(x, y)]; }
  // The slot of (x, y) if its tile has a page, else null.
  const std::uint32_t* find(int x, int y) const {
    const std::uint32_t* p = page(x, y);
    return p ? p + offset(x, y) : nullptr;
  }
  // Counts a new frontier cell (x, y) in its tile (taking a page for the first) and
  // stores its position.
  void add(int x, int y, std::uint32_t pos);
  // Uncounts frontier cell (x, y) (giving the page back after the last).
  void remove(int x, int y);
  // Pages in use (tiles holding frontier cells) and pages allocated (in use or free).
  std::size_t pagesInUse() const { return slabs_.size() * kSlabPages - free_.size(); }
  std::size_t pagesAllocated() const { return slabs_.size() * kSlabPages; }

 private:
  static constexpr int kPageCells = kPageSide * kPageSide;
  static constexpr std::size_t kSlabPages = 64;
  std::size_t tile(int x, int y) const {
    return static_cast<std::size_t>(y >> kPageShift) * tiles_x_ +
           static_cast<std::size_t>(x >> kPageShift);
  }
  static std::size_t offset(int x, int y) {
    return (static_cast<std::size_t>(y & (kPageSide - 1)) << kPageShift) |
           static_cast<std::size_t>(x & (kPageSide - 1));
  }
  std::uint32_t* page(int x, int y) const { return pages_[tile(x, y)]; }
  std::uint32_t* takePage();
  std::size_t tiles_x_ = 0;
  std::vector<std::uint32_t*> pages_;
  std::vector<std::uint16_t> counts_;
  // Pages are cut from slabs (stable addresses) and reused through a free list.
  std::vector<std::unique_ptr<std::uint32_t[]>> slabs_;
  std::vector<std::uint32_t*> free_;
};

/// The valid-frontier rule (SPEC 5): which frontier cells are "big enough for the robot to go
/// through". See docs/valid_frontiers.md.
struct FrontierConfig {
  /// A robot disc centred on the frontier cell must touch no known occupied cell.
  bool require_passable = true;
  /// Side B of a fully unknown square that must lie behind the frontier cell, so slivers
  /// between beams do not count; 0 disables. [Limit: >= 0] [Units: m]
  double min_unknown_block_m = 0.35;
  /// true: some B x B square with the frontier cell at one of its corners is all unknown and
  /// inside the grid (exact; the default). false: one of the 3 x 3 grid-aligned B-blocks around
  /// the cell's block is all unknown (coarser: also admits cells up to ~B inside a scanned room
  /// in front of a doorway, see docs/valid_frontiers.md).
  bool exact_unknown_square = true;
};

/// What the robot knows and what follows from it.
struct MappingConfig {
  /// Robot disc radius for the C-space. [Limit: > 0] [Units: m]
  double robot_radius_m = 0.35;
  FrontierConfig frontier;
};

/// Adds "mapping.*" / "frontier.*" parameters to 'out' (robot radius is set by the robot's).
void describeParameters(FrontierConfig& config, ParameterList& out);

/// What KnowledgeMap::scanBeam did.
struct BeamResult {
  /// Cells that changed state.
  std::size_t changed = 0;
  /// Cells the beam visited (known or not).
  std::size_t visited = 0;
  /// End point: hit cell centre, max-range point, or the last cell before the grid border. [Units:
  /// m]
  Vec2 end;
  /// True if the beam hit an obstacle.
  bool hit = false;
};

/// The knowledge map: unknown/free/occupied per cell, written only by the scanner, with the
/// frontier set and the robot's C-space kept up to date incrementally with every change.
/// Cells only ever go Unknown -> Free or Unknown -> Occupied (the truth is static).
class KnowledgeMap {
 public:
  /// An all-unknown map over 'geometry'; throws InputError for an empty or too large grid
  /// (more than 2^32 - 2 cells) or a robot radius <= 0.
  KnowledgeMap(const GridGeometry& geometry, const MappingConfig& config);

  /// The grid geometry (the truth's).
  const GridGeometry& geometry() const { return geometry_; }
  /// The config it was made with.
  const MappingConfig& config() const { return config_; }
  /// Unknown / Free / Occupied per cell.
  const Grid<CellState>& states() const { return states_; }
  /// State of the cell at flat index 'index'.
  CellState state(std::size_t index) const { return states_[index]; }

  /// Applies a traced beam; returns the number of cells that changed.
  std::size_t applyBeam(const BeamTrace& beam);
  /// Traces and applies one beam in a single pass (the fast path; same result as
  /// traceBeam/traceDivergentBeam followed by applyBeam). Known cells are trusted instead of
  /// the truth, so 'truth' must be the map every earlier beam saw.
  /// If 'newly_free' is given, the cells the beam made free are appended to it.
  BeamResult scanBeam(const TruthMap& truth, Vec2 origin, double angle, const ScannerConfig& config,
                      std::vector<std::uint32_t>* newly_free = nullptr);
  /// Marks one unknown cell free; returns true if it changed (a known cell never changes).
  bool markFree(std::size_t index);
  /// Marks one unknown cell occupied; returns true if it changed.
  bool markOccupied(std::size_t index);

  /// Unknown cell with a 4-neighbour known free cell.
  bool isFrontier(std::size_t index) const { return passage_[index] & PassageMap::kFrontier; }
  /// Number of frontier cells.
  std::size_t frontierCount() const { return frontier_count_; }
  /// The frontier cells the valid-frontier rule has not rejected yet ("candidates", a
  /// superset of the valid ones; the rest are mostly slivers between beams), unordered.
  /// isValidFrontier() drops the cells it rejects from this list: copy it before asking the
  /// rule about its cells in a loop.
  const std::vector<std::uint32_t>& candidateFrontierCells() const { return candidates_; }
  /// All frontier cells, ascending, read off the passage bytes: O(cells), for drawing and
  /// tests.
  std::vector<std::uint32_t> frontierCells() const;
  /// Known free and no known occupied cell within robot_radius_m (centre distance).
  bool isTraversable(std::size_t index) const {
    return states_[index] == CellState::Free && !obstacleWithinRadius(index);
  }
  /// The planner's view of each cell and the candidate frontier cells per block (see
  /// PassageMap), kept up to date with every change.
  const PassageMap& passage() const { return passage_; }
  /// passage() computed from scratch (for tests and validation builds).
  std::uint8_t recomputePassage(std::size_t index) const;
  /// True if a known occupied cell lies within the robot radius of 'index'.
  bool obstacleWithinRadius(std::size_t index) const {
    return (near_obstacles_[index >> 6] >> (index & 63)) & 1u;
  }
  /// Robot disc in cells: cell (x+dx, y+dy) is within the radius iff dx*dx + dy*dy <= this,
  /// where this = floor((robot_radius_m / resolution)^2 + 1e-9).
  int radiusSquaredCells() const { return radius2_cells_; }
  /// A frontier cell that passes the FrontierConfig rule. Remembers cells that fail (the rule
  /// only ever turns true -> false) in their passage byte, so it is not safe to call from two
  /// threads at once.
  bool isValidFrontier(std::size_t index) const;
  /// True if some frontier cell is valid. '*hint' (if given) is tried first and receives the
  /// valid cell found, so repeated calls are O(1) while that cell stays valid; failures are
  /// cached as in isValidFrontier (a rejected cell leaves the candidate list), so a full pass
  /// costs one rule test per candidate not yet asked about.
  bool anyValidFrontier(std::uint32_t* hint = nullptr) const;
  /// PassageMap::candidatesInBlock counted from scratch (for tests).
  int recountCandidatesInBlock(int bx, int by) const;
  /// Side B of the unknown square of the valid-frontier rule; 0 when it is off. [Units: cells]
  int unknownSquareSideCells() const { return square_; }
  /// Side of the grid-aligned blocks whose unknown cells are counted: B for the aligned-block
  /// rule, (B + 1) / 2 for the exact rule (so every B-square holds a whole block). [Units: cells]
  int blockSideCells() const { return block_; }
  /// Unknown cells in block (bx, by) (cells outside the grid count as known).
  int unknownInBlock(int bx, int by) const;
  /// Blocks in the order their first cell became known (each once).
  const std::vector<std::uint32_t>& sweptBlocks() const { return swept_blocks_; }
  /// Number of blocks along x.
  int blocksX() const { return blocks_x_; }
  /// Number of blocks along y.
  int blocksY() const { return blocks_y_; }

  /// Cells that became known are also counted per tile of 2^kTileShift cells a side: while
  /// the count of a set of tiles is unchanged, no cell in them changed (cells only ever go
  /// from unknown to known), so anything computed from those cells still holds.
  static constexpr int kTileShift = 6;
  /// Number of tiles along x.
  int tilesX() const { return tiles_x_; }
  /// Number of tiles along y.
  int tilesY() const { return tiles_y_; }
  /// Cells known in the tiles [tx0, tx1] x [ty0, ty1] (clamped to the grid).
  std::uint64_t knownInTiles(int tx0, int tx1, int ty0, int ty1) const;

  /// Known free cells.
  std::size_t freeCount() const { return free_count_; }
  /// Known occupied cells.
  std::size_t occupiedCount() const { return occupied_count_; }
  /// Incremented whenever a traversable cell stops being traversable (paths must be rechecked).
  std::uint64_t blockedVersion() const { return blocked_version_; }

  /// The traversable cell nearest to 'from' (by centre distance, ties by index) within
  /// 'max_radius_cells', or {-1,-1}.
  Cell nearestTraversable(Cell from, int max_radius_cells) const;

  /// The frontier cells computed from scratch, ascending (for tests and validation builds).
  std::vector<std::uint32_t> recomputeFrontiers() const;
  /// Whether cell (x, y) is a frontier cell, from the states alone (unknown, with a free
  /// 4-neighbour).
  bool recomputeFrontier(int x, int y) const;
  /// isTraversable computed from scratch over the robot disc.
  bool recomputeTraversable(std::size_t index) const;
  /// Unknown cells of block (bx, by), counted from scratch.
  int recountUnknownInBlock(int bx, int by) const;

 private:
  // One span of the robot disc: cells dx in [-half, half] on row dy.
  struct Span {
    int dy;
    int half;
  };

  // Free cells are marked in two passes: states first (setFreeState) for the whole beam, then
  // the frontier (fixFrontierAround), so cells along the beam are never added and removed again.
  void setFreeState(std::size_t i, int x, int y);
  void fixFrontierAround(std::size_t i, int x, int y);
  void flushFree();
  void setOccupied(std::size_t i, int x, int y);
  void addFrontier(std::uint32_t i, int x, int y);
  void removeFrontier(std::uint32_t i, int x, int y);

  void stampObstacle(int x, int y);
  bool blockTest(int x, int y) const;
  bool squareTest(int x, int y) const;
  // The rule's cheap part fails for frontier cell (x, y): a final rejection.
  bool rejectedQuickly(std::size_t i, int x, int y) const;
  // Marks the rule failure of a candidate frontier cell.
  void reject(std::size_t i, int x, int y) const;
  // Rejects the candidates in [x0, x1] x [y0, y1] that the cheap part of the rule fails.
  void rejectQuicklyIn(int x0, int x1, int y0, int y1);

  GridGeometry geometry_;
  MappingConfig config_;
  // See knownInTiles().
  std::vector<std::uint32_t> tile_known_;
  int tiles_x_ = 0, tiles_y_ = 0;
  void countKnownInTile(int x, int y) {
    ++tile_known_[static_cast<std::size_t>(y >> kTileShift) * static_cast<std::size_t>(tiles_x_) +
                  static_cast<std::size_t>(x >> kTileShift)];
  }
  Grid<CellState> states_;
  // Frontier cells, and the candidates among them with where each is in the list. Only
  // candidates are listed: most new frontier cells are slivers rejected at once, which then
  // cost a bit and a count instead of a list slot and a position page.
  std::size_t frontier_count_ = 0;
  mutable std::vector<std::uint32_t> candidates_;
  mutable FrontierPositions candidate_pos_;
  // Takes candidate (x, y) off the list (it left the frontier or the rule rejected it).
  void unlistCandidate(std::uint32_t i, int x, int y) const;
  // Bit i: a known obstacle within the radius of cell i. Bits, so that stampObstacle finds
  // the few cells of a row not flagged yet 64 at a time, and the flags stay in cache.
  std::vector<std::uint64_t> near_obstacles_;
  // See passage(); isValidFrontier() records failures (and the candidate counts) in it.
  mutable PassageMap passage_;
  // Cells that passed the exact square test, with the unknown-cell total of the blocks
  // covering the passing square then: while that total is unchanged (counts only fall), no
  // cell of the square became known, so the cell still passes without a rescan. The search,
  // the goal checks and the goal selectors' frontier regions ask about the same valid cells
  // again and again. One entry per passing frontier cell (a few thousand at most), dropped
  // when the cell leaves the frontier.
  struct SquarePass {
    std::uint32_t unknown_total = 0;
    std::uint16_t bx0 = 0, bx1 = 0, by0 = 0, by1 = 0;
  };
  mutable std::unordered_map<std::uint32_t, SquarePass> square_pass_;
  std::uint32_t unknownInBlocks(int bx0, int bx1, int by0, int by1) const;
  // A block has just stopped being fully unknown: its unknown cells become thin candidates.
  void openBlock(std::uint32_t bx, std::uint32_t by);
  void countKnownInBlock(int x, int y);
  bool recomputeNoObstacleNear(std::size_t index) const;
  std::vector<Span> disc_;
  // Where flushFree() lists the cells it makes free (scanBeam's 'newly_free'), if anywhere.
  std::vector<std::uint32_t>* newly_free_out_ = nullptr;
  // Centre of the last stamped obstacle disc (x < 0: none yet).
  Cell last_stamp_{-1, -1};
  int radius2_cells_ = 0;
  // Unknown-cell counts per block_ x block_ block, row-major, and cell -> block lookups.
  int square_ = 0;
  int block_ = 0;
  int blocks_x_ = 0;
  int blocks_y_ = 0;
  std::vector<std::uint32_t> block_unknown_;
  // Full blocks within two blocks (5 x 5 around each block, at most 25).
  std::vector<std::uint8_t> full_near_;
  // See sweptBlocks(); block_swept_ marks the blocks listed.
  std::vector<std::uint32_t> swept_blocks_;
  std::vector<std::uint8_t> block_swept_;
  void addFullNear(int bx, int by, int delta);
  std::vector<std::uint32_t> block_of_x_;
  std::vector<std::uint32_t> block_row_of_y_;
  // The whole blocks along one axis of the square [s, s + square_ - 1], for each start s.
  struct BlockSpan {
    std::uint32_t lo, hi;  // lo > hi: none
  };
  std::vector<BlockSpan> square_blocks_x_, square_blocks_y_;
  // Every span above holds exactly one block (an odd square side B, blocks of (B + 1) / 2).
  bool single_block_spans_ = false;
  // A full block lies wholly in the square of side square_ with corner (x_lo, y_lo), which
  // lies inside the grid.
  bool anyFullBlockInSquare(int x_lo, int y_lo) const;
  std::size_t free_count_ = 0;
  std::size_t occupied_count_ = 0;
  std::uint64_t blocked_version_ = 0;
  BeamTrace scratch_;
  struct Pending {
    std::uint32_t i;
    int x, y;
  };
  std::vector<Pending> pending_;
};

}  // namespace exsim
