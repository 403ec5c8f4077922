#pragma once

#include <string>

#include "sim/debug_draw.h"

namespace exsim {

/// The layer names parseLayerList accepts, comma separated.
inline constexpr const char* kLayerNames =
    "truth, knowledge, frontiers, valid, wave, grid-path, path, beam, trail, robot";

/// The layers named in 'list' ("knowledge,valid,wave,path"): those on, all others off; "none"
/// turns every layer off. Throws InputError naming the unknown name and the known ones.
DrawLayers parseLayerList(const std::string& list);

}  // namespace exsim
