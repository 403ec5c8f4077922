#pragma once

#include <functional>
#include <optional>
#include <random>
#include <unordered_map>
#include <vector>

#include "planning/information_gain.h"
#include "planning/path_distance_field.h"
#include "strategy/goal_selector.h"

namespace exsim {

/// The simulation's GoalContext for one decision: everything on demand, cached until the
/// decision ends (the context is made anew for each).
class SimGoalContext final : public GoalContext {
 public:
  /// Runs the run's closest-frontier search (at most once per decision).
  using ClosestSearch = std::function<const FrontierSearchResult&()>;

  /// 'allowed' (one byte per cell, 1 = may be a goal) may be null: every cell allowed.
  /// 'start' is the cell distances are measured from (the robot's, relocated into the
  /// C-space if needed; outside the grid: every distance +infinity).
  SimGoalContext(const KnowledgeMap& map, Pose2 pose, double time_s, Cell robot_cell, Cell start,
                 const std::vector<std::uint8_t>* allowed, InformationGainCache& gains,
                 bool cross_thin_unknown, PathDistanceField& field, std::mt19937_64& rng,
                 ClosestSearch closest);

  const KnowledgeMap& knowledge() const override { return map_; }
  Pose2 pose() const override { return pose_; }
  double timeS() const override { return time_s_; }
  Cell robotCell() const override { return robot_cell_; }
  const std::vector<FrontierRegionInfo>& frontierRegions() override;
  double pathDistance(Cell cell, double within_m) override;
  double euclideanDistance(Cell cell) const override;
  double informationGain(Cell cell) override;
  const FrontierSearchResult& closestFrontier() override;
  bool allowed(Cell cell) const override;
  std::mt19937_64& rng() override { return rng_; }

  /// True if the selector asked for the closest-frontier search.
  bool searchedClosest() const { return searched_closest_; }
  /// Cells the path-distance queries settled (planning work).
  std::size_t distanceCellsSettled() const { return field_ready_ ? field_.settled() : 0; }

 private:
  const KnowledgeMap& map_;
  Pose2 pose_;
  double time_s_;
  Cell robot_cell_, start_;
  const std::vector<std::uint8_t>* allowed_;
  InformationGainCache& gain_cache_;
  bool cross_;
  PathDistanceField& field_;
  std::mt19937_64& rng_;
  ClosestSearch closest_;
  bool searched_closest_ = false;
  const FrontierSearchResult* closest_result_ = nullptr;
  bool field_ready_ = false;
  std::optional<std::vector<FrontierRegionInfo>> regions_;
  std::unordered_map<std::size_t, double> gains_;
};

/// The valid frontier regions of 'map' restricted to the allowed cells (null: all), each
/// with its centroid and its cell nearest to 'from' (ties: the smallest index).
std::vector<FrontierRegionInfo> allowedFrontierRegions(const KnowledgeMap& map, Vec2 from,
                                                       const std::vector<std::uint8_t>* allowed);

}  // namespace exsim
