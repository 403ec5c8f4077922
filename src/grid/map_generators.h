#pragma once

#include <cstdint>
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
/// The default resolution of a generated map of this kind. [Units: m]
double defaultResolution(MapKind kind);

/// Generates a map of 'kind' from 'seed': same seed, same cells, on every machine.
/// 'resolution_m' 0 uses defaultResolution(kind).
TruthMap generateMap(MapKind kind, std::uint64_t seed, double resolution_m = 0.0);

}  // namespace exsim
