#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "grid/grid.h"

namespace exsim {

/// The paper's five map kinds.
enum class MapKind { Simple, OfficeEmpty, OfficeCluttered, CampusRoads, CampusBuildings };

/// Parses "simple", "office-empty", "office-cluttered", "campus-roads", "campus-buildings";
/// throws InputError otherwise.
MapKind parseMapKind(const std::string& name);
/// The kind's name as parsed by parseMapKind.
std::string mapKindName(MapKind kind);
/// All kinds, in the paper's order.
std::vector<MapKind> allMapKinds();
/// The default resolution of a generated map of this kind: 0.01 indoor (simple, office-*),
/// 0.05 outdoor (campus-*). [Units: m]
double defaultResolution(MapKind kind);
/// The coarsest resolution a generator accepts: 0.1 indoor, 0.5 outdoor. [Units: m]
double coarsestResolution(MapKind kind);
/// The robot radius the generators guarantee room for: the free cells where a disc of this
/// radius fits form one 8-connected region, and all free cells one 4-connected region. [Units: m]
inline constexpr double kGeneratorRobotRadiusM = 0.35;
/// Width and height of a generated map of this kind: simple 10 x 8, office-* 25 x 15,
/// campus-* 150 x 100. [Units: m]
Vec2 generatedSizeM(MapKind kind);
/// The grid a generated map of 'kind' has at 'resolution_m' (0 = default): origin (0, 0),
/// ceil(size / resolution) cells per side. Throws InputError for a resolution outside
/// (0, coarsestResolution(kind)].
GridGeometry generatedGeometry(MapKind kind, double resolution_m = 0.0);

/// A map of a generated family, named "KIND@SEED" ("office-cluttered@17").
struct GeneratedMapName {
  MapKind kind = MapKind::Simple;
  std::uint64_t seed = 0;
};
/// Parses "KIND@SEED" (SEED a whole number); nullopt for any other text.
std::optional<GeneratedMapName> parseGeneratedMapName(const std::string& name);
/// "KIND@SEED", as parsed by parseGeneratedMapName.
std::string generatedMapName(MapKind kind, std::uint64_t seed);

/// Generates a map of 'kind' from 'seed': same seed, same cells, on every machine.
/// 'resolution_m' 0 uses defaultResolution(kind). The layout is drawn in whole centimetres
/// and then rasterised (a cell takes the state of the shape holding its centre), so one seed
/// gives the same world at every resolution. Throws InputError for a bad resolution or more
/// than kDefaultMaxCells cells.
TruthMap generateMap(MapKind kind, std::uint64_t seed, double resolution_m = 0.0);

}  // namespace exsim
