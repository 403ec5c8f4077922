#include "grid/bundled_maps.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "grid/error.h"
#include "grid/map_generators.h"
#include "grid/map_io.h"
#include "grid/raster_image.h"

#ifndef EXSIM_MAPS_DIR
#define EXSIM_MAPS_DIR "maps"
#endif

namespace exsim {

namespace {

namespace fs = std::filesystem;

BundledMapInfo describeGenerated(MapKind kind) {
  const GridGeometry g = generatedGeometry(kind);
  BundledMapInfo info;
  info.name = mapKindName(kind);
  info.kind = info.name;
  info.source = "generated: " + info.name + " seed " + std::to_string(kBundledMapSeed);
  info.width_m = g.widthM();
  info.height_m = g.heightM();
  info.resolution_m = g.resolution;
  info.cells = static_cast<long long>(g.size());
  return info;
}

// A real map's folder: NAME/NAME.yaml under the maps folder.
std::string realMapYaml(const std::string& name) {
  return (fs::path(bundledMapsDir()) / name / (name + ".yaml")).string();
}

bool plainName(const std::string& name) {
  return !name.empty() && name != "." && name != ".." &&
         name.find_first_of("/\\") == std::string::npos;
}

}  // namespace

std::string bundledMapsDir() {
  const char* env = std::getenv("EXSIM_MAPS_DIR");
  if (env && *env) return env;
  return EXSIM_MAPS_DIR;
}

BundledMapInfo describeRosMap(const std::string& name, const std::string& yaml_path) {
  const RosMapYaml y = readRosMapYaml(yaml_path);
  RasterSize size;
  try {
    size = readRasterSize(y.image);
  } catch (const InputError& e) {
    throw InputError(yaml_path + ": 'image': " + e.what());
  }
  BundledMapInfo info;
  info.name = name;
  info.kind = "ros";
  info.source = yaml_path;
  info.resolution_m = y.resolution;
  info.width_m = size.width * y.resolution;
  info.height_m = size.height * y.resolution;
  info.cells = static_cast<long long>(size.width) * size.height;
  return info;
}

std::vector<BundledMapInfo> bundledMaps() {
  std::vector<BundledMapInfo> maps;
  for (const MapKind k : allMapKinds()) maps.push_back(describeGenerated(k));
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(bundledMapsDir(), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::error_code ec2;
    if (it->is_directory(ec2) && fs::is_regular_file(realMapYaml(name), ec2)) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  for (const auto& n : names) {
    // A generated kind's name wins over a folder of the same name.
    if (std::any_of(maps.begin(), maps.end(), [&](const auto& m) { return m.name == n; })) continue;
    maps.push_back(describeRosMap(n, realMapYaml(n)));
  }
  return maps;
}

std::optional<BundledMapInfo> findBundledMap(const std::string& name) {
  for (const MapKind k : allMapKinds()) {
    if (mapKindName(k) == name) return describeGenerated(k);
  }
  if (!plainName(name)) return std::nullopt;
  const std::string yaml = realMapYaml(name);
  std::error_code ec;
  if (!fs::is_regular_file(yaml, ec)) return std::nullopt;
  return describeRosMap(name, yaml);
}

}  // namespace exsim
