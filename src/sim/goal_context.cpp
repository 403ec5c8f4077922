#include "sim/goal_context.h"

#include <cmath>
#include <limits>

#include "mapping/frontier_regions.h"
#include "planning/information_gain.h"

namespace exsim {

std::vector<FrontierRegionInfo> allowedFrontierRegions(const KnowledgeMap& map, Vec2 from,
                                                       const std::vector<std::uint8_t>* allowed) {
  const GridGeometry& g = map.geometry();
  std::vector<FrontierRegionInfo> out;
  for (FrontierRegion& r : validFrontierRegions(map)) {
    FrontierRegionInfo info;
    if (allowed == nullptr) {
      info.cells = std::move(r.cells);
    } else {
      for (const std::uint32_t c : r.cells) {
        if ((*allowed)[c]) info.cells.push_back(c);
      }
    }
    if (info.cells.empty()) continue;
    double sx = 0.0, sy = 0.0, best = std::numeric_limits<double>::infinity();
    for (const std::uint32_t c : info.cells) {
      const Vec2 p = g.cellCenter(g.cellAt(c));
      sx += p.x, sy += p.y;
      const double d = std::hypot(p.x - from.x, p.y - from.y);
      if (d < best) best = d, info.nearest_cell = g.cellAt(c);
    }
    const auto n = static_cast<double>(info.cells.size());
    info.centroid = {sx / n, sy / n};
    info.id = static_cast<int>(out.size());
    out.push_back(std::move(info));
  }
  return out;
}

SimGoalContext::SimGoalContext(const KnowledgeMap& map, Pose2 pose, double time_s, Cell robot_cell,
                               Cell start, const std::vector<std::uint8_t>* allowed,
                               InformationGainCache& gains, bool cross_thin_unknown,
                               PathDistanceField& field, std::mt19937_64& rng,
                               ClosestSearch closest)
    : map_(map),
      pose_(pose),
      time_s_(time_s),
      robot_cell_(robot_cell),
      start_(start),
      allowed_(allowed),
      gain_cache_(gains),
      cross_(cross_thin_unknown),
      field_(field),
      rng_(rng),
      closest_(std::move(closest)) {}

const std::vector<FrontierRegionInfo>& SimGoalContext::frontierRegions() {
  if (!regions_) regions_ = allowedFrontierRegions(map_, {pose_.x, pose_.y}, allowed_);
  return *regions_;
}

double SimGoalContext::pathDistance(Cell cell, double within_m) {
  if (!field_ready_) {
    field_.reset(map_, start_, cross_);
    field_ready_ = true;
  }
  return field_.distanceM(cell, within_m);
}

double SimGoalContext::euclideanDistance(Cell cell) const {
  const Vec2 p = map_.geometry().cellCenter(cell);
  return std::hypot(p.x - pose_.x, p.y - pose_.y);
}

double SimGoalContext::informationGain(Cell cell) {
  const GridGeometry& g = map_.geometry();
  if (!g.contains(cell)) return 0.0;
  const std::size_t i = g.index(cell);
  const auto it = gains_.find(i);
  if (it != gains_.end()) return it->second;
  const double a = gain_cache_.gain(map_, cell);
  gains_.emplace(i, a);
  return a;
}

const FrontierSearchResult& SimGoalContext::closestFrontier() {
  if (!searched_closest_) {
    searched_closest_ = true;
    closest_result_ = &closest_();
  }
  return *closest_result_;
}

bool SimGoalContext::allowed(Cell cell) const {
  const GridGeometry& g = map_.geometry();
  if (!g.contains(cell)) return false;
  return allowed_ == nullptr || (*allowed_)[g.index(cell)] != 0;
}

}  // namespace exsim
