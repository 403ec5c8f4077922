#include "viewer/layer_list.h"

#include <gtest/gtest.h>

#include "grid/error.h"

namespace exsim {
namespace {

TEST(LayerList, NamedLayersOnAllOthersOff) {
  const DrawLayers l = parseLayerList("knowledge, wave,path,robot");
  EXPECT_TRUE(l.knowledge);
  EXPECT_TRUE(l.distance_wave);
  EXPECT_TRUE(l.path);
  EXPECT_TRUE(l.robot);
  EXPECT_FALSE(l.truth);
  EXPECT_FALSE(l.frontiers);
  EXPECT_FALSE(l.valid_frontiers);
  EXPECT_FALSE(l.grid_path);
  EXPECT_FALSE(l.beam);
  EXPECT_FALSE(l.trail);
}

TEST(LayerList, EveryNameTurnsOnItsOwnLayer) {
  const DrawLayers l =
      parseLayerList("truth,knowledge,frontiers,valid,wave,grid-path,path,beam,trail,robot");
  EXPECT_TRUE(l.truth && l.knowledge && l.frontiers && l.valid_frontiers && l.distance_wave &&
              l.grid_path && l.path && l.beam && l.trail && l.robot);
  const DrawLayers none = parseLayerList("none");
  EXPECT_FALSE(none.truth || none.knowledge || none.frontiers || none.valid_frontiers ||
               none.distance_wave || none.grid_path || none.path || none.beam || none.trail ||
               none.robot);
}

TEST(LayerList, UnknownNameIsAnInputErrorListingTheNames) {
  try {
    parseLayerList("knowledge,waves");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'waves'"), std::string::npos) << m;
    EXPECT_NE(m.find("grid-path"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace exsim
