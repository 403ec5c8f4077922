#pragma once

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "grid/cell.h"
#include "mapping/knowledge_map.h"

namespace exsim {

/// Rays of the information-gain estimate: one every 360 / kGainRays degrees.
inline constexpr int kGainRays = 90;

/// The cells each gain ray visits, as offsets from the cell it starts in: ray k (angle
/// k * 2 pi / kGainRays) at step s (distance s * resolution from the cell's centre) is in the
/// cell floor(0.5 + s cos) , floor(0.5 + s sin) away. Integer offsets from a cell centre are
/// the same for every cell, so they are computed once per range and resolution.
class GainRays {
 public:
  GainRays() = default;
  GainRays(double range_m, double resolution_m);
  int steps() const { return steps_; }
  /// Offset of ray k at step s (1 <= s <= steps()).
  int dx(int k, int s) const { return dx_[static_cast<std::size_t>(k) * steps_ + (s - 1)]; }
  int dy(int k, int s) const { return dy_[static_cast<std::size_t>(k) * steps_ + (s - 1)]; }
  double range() const { return range_m_; }
  double resolution() const { return resolution_m_; }

 private:
  double range_m_ = 0.0, resolution_m_ = 0.0;
  int steps_ = 0;
  std::vector<std::int32_t> dx_, dy_;
};

/// The unknown area a 360 degree scan from the centre of 'from' would see on the knowledge
/// map, within the rays' range: kGainRays rays, each walked in steps of one resolution from
/// the centre outwards (the cells of GainRays) through free and unknown cells and stopped by
/// the first known occupied cell or the grid's edge. Each unknown step at distance r adds the
/// area of its slice of the ray's sector, r * (2 pi / kGainRays) * resolution, so the sum
/// estimates square metres independently of the ray count. [Units: m^2]
double informationGain(const KnowledgeMap& map, Cell from, const GainRays& rays);
/// The same with rays made for this call.
double informationGain(const KnowledgeMap& map, Cell from, double range_m);

/// informationGain() from cell centres, remembered across decisions: a gain is computed
/// again only once some cell its rays could reach has become known (KnowledgeMap's tile
/// counts of the square around the cell changed), so the answers are exactly those of a
/// fresh computation. Candidates far from where the robot scans keep theirs for free.
class InformationGainCache {
 public:
  /// Forgets everything and measures gains within 'range_m' from now on.
  void reset(double range_m);
  /// The gain of a scan from the centre of 'cell' (0 outside the grid).
  double gain(const KnowledgeMap& map, Cell cell);
  /// Gains computed (not reused) since reset().
  std::size_t computed() const { return computed_; }

 private:
  struct Entry {
    double gain;
    std::uint64_t known;  // knownInTiles() of the cell's square when it was computed
  };
  double range_m_ = 0.0;
  GainRays rays_;  // made for the first map's resolution
  std::unordered_map<std::uint32_t, Entry> entries_;
  std::size_t computed_ = 0;
};

}  // namespace exsim
