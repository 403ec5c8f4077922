#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "grid/grid.h"

namespace exsim {

/// How ROS map_server interprets pixel shades (nav2 map_io semantics).
enum class MapMode { Trinary, Scale, Raw };

/// What a cell of an input map that is neither free nor occupied becomes in the ground truth.
enum class UnknownAs { Occupied, Free };

/// An input map as read: tri-state cells (Unknown kept) at the file's own resolution.
struct RawMap {
  /// Geometry at the file's resolution; origin from the YAML (yaw is recorded, not applied).
  GridGeometry geometry;
  /// Free / Occupied / Unknown per cell, row 0 at the bottom.
  Grid<CellState> cells;
  /// Origin yaw from the YAML. [Units: rad]
  double origin_yaw = 0.0;
};

/// Options for loading any map (bundled name, ROS YAML, plain PNG/PGM, HouseExpo JSON).
struct MapLoadOptions {
  /// Simulation resolution; 0 keeps the map's own. Finer up-samples, coarser down-samples
  /// with "occupied wins". [Limit: >= 0] [Units: m]
  double resolution_m = 0.0;
  /// Resolution of a plain PNG/PGM image (required for those) and the rasterisation
  /// resolution of HouseExpo JSON (default 0.01). [Units: m]
  double image_resolution_m = 0.0;
  /// Unknown input pixels count as occupied unless this says otherwise.
  UnknownAs unknown_as = UnknownAs::Occupied;
  /// Largest grid accepted, after resampling. [Limit: > 0] [Units: cells]
  std::size_t max_cells = std::size_t{200} * 1000 * 1000;
};

/// A map ready to simulate.
struct LoadedMap {
  /// Bundled name, or the file's stem.
  std::string name;
  /// Map kind ("simple", ..., "ros", "image", "houseexpo").
  std::string kind;
  /// Where it came from (path, or "generated: KIND seed N").
  std::string source;
  /// Ground truth at the simulation resolution: Free or Occupied only.
  TruthMap truth;
};

/// Loads a bundled map by name or a map file by path; throws InputError naming the file and
/// field on any problem.
LoadedMap loadMap(const std::string& name_or_path, const MapLoadOptions& options = {});

/// Reads a ROS map_server YAML and its image (PGM P2/P5 8/16-bit, PNG gray/GA/RGB/RGBA).
RawMap loadRosMap(const std::string& yaml_path);

/// Reads a plain PNG/PGM image as a map (trinary with default thresholds) at 'resolution_m'.
RawMap loadImageMap(const std::string& image_path, double resolution_m);

/// Reads a HouseExpo JSON (polygon 'verts' in metres = free space) at 'resolution_m'.
RawMap loadHouseExpo(const std::string& json_path, double resolution_m);

/// Writes PREFIX.yaml and PREFIX.pgm (trinary: 254 free, 0 occupied, 205 unknown).
void saveRosMap(const std::string& prefix, const RawMap& map);

/// Turns a tri-state map into ground truth.
TruthMap toTruth(const RawMap& map, UnknownAs unknown_as);

/// Resamples ground truth to a new resolution: finer copies cells, coarser marks a cell
/// occupied if any source cell it covers is occupied.
TruthMap resample(const TruthMap& truth, double resolution_m);

}  // namespace exsim
