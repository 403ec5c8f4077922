#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "grid/grid.h"

namespace exsim {

/// How ROS map_server interprets pixel shades (nav2 map_io semantics; docs/conventions.md).
enum class MapMode { Trinary, Scale, Raw };

/// Parses "trinary", "scale", "raw" (as nav2 spells them); throws InputError otherwise.
MapMode parseMapMode(const std::string& name);
/// The mode's name as parsed by parseMapMode.
std::string mapModeName(MapMode mode);

/// The default largest grid a loader accepts. [Units: cells]
inline constexpr std::size_t kDefaultMaxCells = std::size_t{200} * 1000 * 1000;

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
  /// Largest grid accepted, both as read (image header, HouseExpo extent) and after
  /// resampling; checked before anything is allocated. [Limit: > 0] [Units: cells]
  std::size_t max_cells = kDefaultMaxCells;
};

/// The fields of a ROS map_server YAML, validated.
struct RosMapYaml {
  /// The image path, resolved against the YAML's folder when relative.
  std::string image;
  /// Metres per pixel. [Limit: > 0] [Units: m]
  double resolution = 0.0;
  /// World pose of the lower-left pixel's lower-left corner. [Units: m, m, rad]
  double origin_x = 0.0, origin_y = 0.0, origin_yaw = 0.0;
  /// True: dark pixels are free, light ones occupied.
  bool negate = false;
  /// occ > occupied_thresh is occupied. [Limit: [0, 1], > free_thresh]
  double occupied_thresh = 0.65;
  /// occ < free_thresh is free. [Limit: [0, 1]]
  double free_thresh = 0.196;
  /// Trinary when the key is absent.
  MapMode mode = MapMode::Trinary;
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

/// Reads and validates a ROS map_server YAML (not its image); throws InputError naming the
/// file, line and key.
RosMapYaml readRosMapYaml(const std::string& yaml_path);

/// Reads a ROS map_server YAML and its image (PGM P2/P5 8/16-bit, PNG gray/GA/RGB/RGBA).
RawMap loadRosMap(const std::string& yaml_path);
/// Same, refusing images of more than 'max_cells' pixels before allocating them.
RawMap loadRosMap(const std::string& yaml_path, std::size_t max_cells);

/// Reads a plain PNG/PGM image as a map (trinary with default thresholds) at 'resolution_m'.
RawMap loadImageMap(const std::string& image_path, double resolution_m);
/// Same, refusing images of more than 'max_cells' pixels before allocating them.
RawMap loadImageMap(const std::string& image_path, double resolution_m, std::size_t max_cells);

/// Reads a HouseExpo JSON (polygon 'verts' in metres = free space) at 'resolution_m'.
RawMap loadHouseExpo(const std::string& json_path, double resolution_m);
/// Same, refusing grids of more than 'max_cells' cells before allocating them.
RawMap loadHouseExpo(const std::string& json_path, double resolution_m, std::size_t max_cells);

/// Writes PREFIX.yaml and PREFIX.pgm (trinary: 254 free, 0 occupied, 205 unknown).
void saveRosMap(const std::string& prefix, const RawMap& map);

/// Turns a tri-state map into ground truth.
TruthMap toTruth(const RawMap& map, UnknownAs unknown_as);

/// Resamples ground truth to a new resolution: finer copies cells, coarser marks a cell
/// occupied if any source cell it covers is occupied.
TruthMap resample(const TruthMap& truth, double resolution_m);

/// The grid resample() makes: same origin, ceil(extent / resolution) cells per side (cells
/// reaching past the source's extent are occupied). Throws InputError for a resolution that
/// is not finite and > 0, or a grid too large to index.
GridGeometry resampledGeometry(const GridGeometry& geometry, double resolution_m);

}  // namespace exsim
