#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "grid/bit_mask.h"
#include "grid/grid.h"
#include "sim/reachable.h"

namespace exsim {

/// A set of cells in ascending order, one bit per cell of the grid (the start candidates: a
/// vector of 32-bit indices would take 4 bytes for each of a large share of the cells), with
/// the k-th cell found through a count per 512 cells.
class CellSet {
 public:
  CellSet() = default;
  /// An empty set over a grid of 'cells' cells.
  explicit CellSet(std::size_t cells);
  /// Adds cell 'i'; the k-th cell and the size are valid after finish().
  void insert(std::size_t i) { words_[i >> 6] |= std::uint64_t{1} << (i & 63); }
  /// Counts the cells (call once, after the last insert()).
  void finish();
  bool contains(std::size_t i) const {
    return i < cells_ && ((words_[i >> 6] >> (i & 63)) & 1u) != 0;
  }
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  /// The k-th smallest cell (k < size()).
  std::uint32_t operator[](std::size_t k) const;

  /// Iterates the cells in ascending order.
  class Iterator {
   public:
    using value_type = std::uint32_t;
    using difference_type = std::ptrdiff_t;
    Iterator() = default;
    Iterator(const CellSet* set, std::size_t i) : set_(set), i_(i) { skip(); }
    std::uint32_t operator*() const { return static_cast<std::uint32_t>(i_); }
    Iterator& operator++() {
      ++i_;
      skip();
      return *this;
    }
    Iterator operator++(int) {
      Iterator t = *this;
      ++*this;
      return t;
    }
    bool operator==(const Iterator& o) const { return i_ == o.i_; }

   private:
    void skip();
    const CellSet* set_ = nullptr;
    std::size_t i_ = 0;
  };
  Iterator begin() const { return {this, 0}; }
  Iterator end() const { return {this, cells_}; }

 private:
  static constexpr int kWordsPerCount = 8;
  std::size_t cells_ = 0, size_ = 0;
  std::vector<std::uint64_t> words_;
  // Cells in the words before each group of kWordsPerCount words.
  std::vector<std::uint32_t> before_;
};

/// One 4-connected component of the truth's free cells.
struct FreeComponent {
  /// The component's cells.
  BitMask mask;
  /// Its number of cells.
  std::size_t size = 0;
};

/// A ground-truth map prepared once for many runs (shared read-only across threads):
/// the clearance of every cell; free-space components, start candidates and reachable areas
/// on demand, each computed once and shared.
struct World {
  /// Map name as given by the user (bundled name or file stem).
  std::string name;
  /// Where it came from.
  std::string source;
  TruthMap truth;
  /// The map's own resolution, before map.resolution_m changed it. [Units: m]
  double native_resolution_m = 0.0;
  /// Largest value of clearance: distances from it up are stored as it.
  static constexpr std::uint8_t kClearanceMax = 0xFF;
  /// Distance from each cell centre to the nearest occupied cell centre (or a cell just
  /// beyond the border) in whole cells, rounded down and saturated at kClearanceMax: a lower
  /// bound within a cell, one byte a cell, for shortcuts whose "not sure" answer is checked
  /// exactly (the contact test, lines of sight). Exact rules (start candidates, C-space)
  /// threshold the distances themselves (sitesWithin). [Units: cells]
  Grid<std::uint8_t> clearance;
  /// A lower bound of the clearance of cell 'i', within a cell. [Units: m]
  double clearanceLowerBoundM(std::size_t i) const {
    return clearance[i] * truth.geometry().resolution;
  }
  /// The exact clearance of 'cell', as a float (brute force around it: for diagnostics and
  /// tests). [Units: m]
  float exactClearanceM(Cell cell) const;
  /// The float clearance of a squared distance of 'd2' cells^2 on this grid. [Units: m]
  float clearanceFromSquared(double d2) const {
    return static_cast<float>(std::sqrt(static_cast<float>(d2)) * truth.geometry().resolution);
  }

 private:
  mutable std::mutex cache_mutex_;
  mutable std::map<double, CellSet> candidates_;
  mutable std::vector<std::shared_ptr<const FreeComponent>> components_;
  mutable std::vector<std::shared_ptr<const ReachableObservable>> reachable_;

 public:
  /// True only if a disc of 'radius_m' around 'center' overlaps no occupied cell and no cell
  /// outside the grid (the contact test's rule), judged from the clearance of the centre's
  /// cell alone; false says nothing. [Units: m]
  bool discSurelyClear(Vec2 center, double radius_m) const;

  /// The 4-connected free-space component holding 'cell' (a diagonal between two wall cells
  /// is no way through), computed once per component and shared (thread-safe); null if the
  /// cell is outside the grid or not free.
  std::shared_ptr<const FreeComponent> cachedComponent(Cell cell) const;

  /// startCandidates(*this, radius_m), computed once per radius and shared (thread-safe).
  const CellSet& cachedStartCandidates(double radius_m) const;

  /// computeReachableObservable for the reachable component holding 'start': computed once
  /// per (radius, range, component) and shared by every run on this world (thread-safe).
  /// Without 'with_witness' the witnesses may be left out (a run needs none).
  std::shared_ptr<const ReachableObservable> cachedReachable(Cell start, double cspace_radius_m,
                                                             double max_range_m,
                                                             bool with_witness = false) const;

  /// Builds the clearance of 'truth'; 'native_resolution_m' (0: the
  /// truth's) is the map's own resolution.
  static std::shared_ptr<const World> prepare(std::string name, std::string source, TruthMap truth,
                                              double native_resolution_m = 0.0);
};

/// Cells that a robot of 'radius_m' may start on: free, clearance above the radius, in the
/// largest such 8-connected region (so the robot never starts in a nook it cannot leave).
CellSet startCandidates(const World& world, double radius_m);

/// A start pose drawn uniformly from 'candidates' with a uniform heading, from 'seed' alone
/// (bit-exact on every platform); throws InputError if there is no candidate.
Pose2 drawStart(const World& world, const CellSet& candidates, std::uint64_t seed);

/// Exact squared Euclidean distance transform (Felzenszwalb-Huttenlocher) to the cells where
/// 'is_site' is true, in cells squared; cells outside the grid are sites if 'border_is_site'.
std::vector<float> squaredDistanceTransform(int width, int height,
                                            const std::vector<std::uint8_t>& is_site,
                                            bool border_is_site);

}  // namespace exsim
