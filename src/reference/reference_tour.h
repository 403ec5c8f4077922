#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "grid/cell.h"
#include "grid/grid.h"
#include "sim/sim_config.h"
#include "sim/world.h"

namespace exsim {

// The offline reference tour (issue 17 §2, docs/reference_tour.md): with the whole map known,
// stationary 360-degree scans at viewpoints that together see the reachable observable area,
// visited from the start in a short order. Its length is an upper bound of the optimal
// exploration path, so path_length / tour_length estimates the competitive ratio from below.

/// Knobs of the computation; the defaults keep it well under a run's time on the bundled maps.
struct ReferenceOptions {
  /// Above this many cells the map is coarsened by an integer factor (a coarse cell is
  /// occupied if any of its cells is: rays are blocked earlier, never later).
  std::size_t max_work_cells = 400'000;
  /// Above this many reachable observable cells, the targets are the cells of a sub-lattice
  /// (every k-th column and row).
  std::size_t max_targets = 120'000;
  /// 0: every reachable observable cell must be seen (the strict tour). > 0: squares of this
  /// side holding an observable cell must each have one cell seen, the scale at which an
  /// exploration run ends (referenceBlockM; swept_coverage counts the same). [Units: m]
  double target_block_m = 0.0;
  /// Candidate viewpoints: the cells of R on a square lattice with about this many points at
  /// most, and no closer than this (the scale of the robot: viewpoints closer than its radius
  /// see nearly the same). [Units: m]
  std::size_t max_candidates = 400;
  double min_candidate_spacing_m = 0.5;
  /// The exact set cover (GLPK branch and bound, with row generation) runs when there are at
  /// most this many candidates, for at most this much work (branch-and-bound callbacks times
  /// the rows of the problem, summed over the rounds: a work limit, so the result is the same
  /// on every machine); the time limit is a safety net only. [Units: s]
  std::size_t ilp_max_candidates = 600;
  std::size_t ilp_max_rows = 2000;
  long ilp_work_limit = 150'000;
  double ilp_time_limit_s = 60.0;
  bool use_ilp = true;
  /// Threads for the candidates' visibility (0: every core). The result does not depend on
  /// it; exsim bench uses 1 (its runs already fill the cores).
  int threads = 0;
};

struct ReferenceTour {
  Pose2 start;
  /// The viewpoints in visiting order; the first is the start (every run begins with a scan).
  std::vector<Vec2> viewpoints;
  /// The driven path through them (grid paths on the working grid). [Units: m]
  std::vector<Vec2> path;
  double tour_length_m = 0.0;
  /// Driving at the cruise speed plus one scan period per viewpoint. [Units: s]
  double tour_time_s = 0.0;
  /// The reachable observable area of the working grid. [Units: m^2]
  double observable_area_m2 = 0.0;
  /// Working grid resolution and the target lattice step (1 = every cell). [Units: m]
  double work_resolution_m = 0.0;
  int target_stride = 1;
  /// The target squares' side on the working grid, 0 for single cells. [Units: m]
  double target_block_m = 0.0;
  std::size_t targets = 0;
  std::size_t candidates = 0;
  /// Viewpoints (start included) of the greedy cover and, if run, of the ILP.
  std::size_t greedy_viewpoints = 0;
  std::optional<std::size_t> ilp_viewpoints;
  /// The ILP's lower bound on the number of viewpoints, and the relative gap of the cover
  /// used, (viewpoints - bound) / viewpoints; empty when the ILP did not run.
  std::optional<double> ilp_lower_bound;
  std::optional<double> cover_gap;
  /// "glpk-ilp (optimal)", "glpk-ilp (time limit)" or "greedy".
  std::string cover_solver;
  /// The TSP heuristic whose open tour was kept (LEMON).
  std::string tsp_solver;
  /// Targets no viewpoint sees after repair (0 unless a target is unreachable by any ray).
  std::size_t unseen_targets = 0;
  double wall_s = 0.0;
};

/// The side of the squares in which exploration counts a region explored when one cell is
/// known (the knowledge map's swept blocks: half the valid-frontier square with the exact
/// rule, else the square): ReferenceOptions::target_block_m for a tour at the run's scale.
/// [Units: m]
double referenceBlockM(const SimConfig& config);

/// The reference tour on 'world' from 'start', for the robot, scanner and C-space of 'config'.
/// Deterministic. Throws InputError if the start is not in free space.
ReferenceTour computeReferenceTour(const World& world, const SimConfig& config, Pose2 start,
                                   const ReferenceOptions& options = {});

/// The cells a stationary 360-degree scan from 'from' sees on 'truth' within 'range_cells'
/// (centre distance): rays fanned densely enough that neighbouring rays are at most half a
/// cell apart where they end, each stopping at the first occupied cell. 1 per cell in 'seen'
/// (resized to the grid; not cleared, so scans accumulate); returns the cells newly marked.
std::size_t markScanVisible(const TruthMap& truth, Cell from, double range_cells,
                            std::vector<std::uint8_t>& seen);

}  // namespace exsim
