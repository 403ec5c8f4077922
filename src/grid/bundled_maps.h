#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace exsim {

/// A map shipped with exsim, loadable by name.
struct BundledMapInfo {
  std::string name;
  /// "simple", "office-empty", ... for generated maps; "ros" for real maps.
  std::string kind;
  /// For real maps: the YAML path; for generated ones: "generated: KIND seed N".
  std::string source;
  /// Width and height, resolution, cell count (filled by describe()).
  double width_m = 0, height_m = 0, resolution_m = 0;
  long long cells = 0;
};

/// The seed of the bundled generated maps ("simple" is generateMap(Simple, kBundledMapSeed)).
inline constexpr std::uint64_t kBundledMapSeed = 1;

/// All bundled maps: the five paper kinds at fixed seeds, then the real maps in maps/
/// (each folder NAME holding NAME/NAME.yaml), sorted by name.
std::vector<BundledMapInfo> bundledMaps();
/// The bundled map called 'name', if any.
std::optional<BundledMapInfo> findBundledMap(const std::string& name);
/// The folder holding the bundled real maps (EXSIM_MAPS_DIR env, else the build's default).
std::string bundledMapsDir();
/// Describes one real map from its YAML and image header (kind "ros", source = the YAML).
BundledMapInfo describeRosMap(const std::string& name, const std::string& yaml_path);

}  // namespace exsim
