#include "viewer/layer_list.h"

#include <sstream>

#include "grid/error.h"

namespace exsim {

DrawLayers parseLayerList(const std::string& list) {
  DrawLayers l;
  l.truth = l.knowledge = l.frontiers = l.valid_frontiers = l.distance_wave = false;
  l.grid_path = l.path = l.beam = l.trail = l.robot = false;
  std::stringstream ss(list);
  std::string name;
  while (std::getline(ss, name, ',')) {
    // Spaces around names are allowed ("knowledge, path").
    const auto b = name.find_first_not_of(' ');
    const auto e = name.find_last_not_of(' ');
    name = b == std::string::npos ? "" : name.substr(b, e - b + 1);
    if (name == "truth") {
      l.truth = true;
    } else if (name == "knowledge") {
      l.knowledge = true;
    } else if (name == "frontiers") {
      l.frontiers = true;
    } else if (name == "valid") {
      l.valid_frontiers = true;
    } else if (name == "wave") {
      l.distance_wave = true;
    } else if (name == "grid-path") {
      l.grid_path = true;
    } else if (name == "path") {
      l.path = true;
    } else if (name == "beam") {
      l.beam = true;
    } else if (name == "trail") {
      l.trail = true;
    } else if (name == "robot") {
      l.robot = true;
    } else if (name != "none") {
      throw InputError("--layers: unknown layer '" + name +
                       "', expected names from: " + kLayerNames + " (or none)");
    }
  }
  return l;
}

}  // namespace exsim
