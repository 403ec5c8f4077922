#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "grid/grid.h"
#include "sim/reachable.h"

namespace exsim {

/// One 4-connected component of the truth's free cells.
struct FreeComponent {
  /// 1 on the component's cells.
  std::vector<std::uint8_t> mask;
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
  /// Distance from each cell centre to the nearest occupied cell centre (or the border). [Units: m]
  Grid<float> clearance;

 private:
  mutable std::mutex cache_mutex_;
  mutable std::map<double, std::vector<std::uint32_t>> candidates_;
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
  const std::vector<std::uint32_t>& cachedStartCandidates(double radius_m) const;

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
std::vector<std::uint32_t> startCandidates(const World& world, double radius_m);

/// A start pose drawn uniformly from 'candidates' with a uniform heading, from 'seed' alone
/// (bit-exact on every platform); throws InputError if there is no candidate.
Pose2 drawStart(const World& world, const std::vector<std::uint32_t>& candidates,
                std::uint64_t seed);

/// Exact squared Euclidean distance transform (Felzenszwalb-Huttenlocher) to the cells where
/// 'is_site' is true, in cells squared; cells outside the grid are sites if 'border_is_site'.
std::vector<float> squaredDistanceTransform(int width, int height,
                                            const std::vector<std::uint8_t>& is_site,
                                            bool border_is_site);

}  // namespace exsim
