#pragma once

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

/// All bundled maps: the five paper kinds at fixed seeds, then the real maps in maps/.
std::vector<BundledMapInfo> bundledMaps();
/// The bundled map called 'name', if any.
std::optional<BundledMapInfo> findBundledMap(const std::string& name);
/// The folder holding the bundled real maps (EXSIM_MAPS_DIR env, else the build's default).
std::string bundledMapsDir();

}  // namespace exsim
