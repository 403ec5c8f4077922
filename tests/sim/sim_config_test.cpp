// Config files at the edges: what the fuzz targets found or were built to check.
#include "sim/sim_config.h"

#include <gtest/gtest.h>

#include <string>

#include "grid/error.h"

namespace exsim {
namespace {

std::string loadError(const std::string& text) {
  SimConfig config;
  try {
    loadConfigYaml(config, text, "c.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Nine levels of ten aliases to the level below: 10^9 settings if expanded.
std::string aliasBomb(const std::string& leaf) {
  std::string text = "l0: &l0 " + leaf + "\n";
  // Appended piece by piece: "x" + std::to_string(...) trips GCC 12's -Wrestrict.
  for (int level = 1; level < 9; ++level) {
    const std::string name = std::to_string(level), below = std::to_string(level - 1);
    text.append("l").append(name).append(": &l").append(name).append(" {");
    for (int k = 0; k < 10; ++k) {
      text.append(k ? ", k" : "k").append(std::to_string(k)).append(": *l").append(below);
    }
    text += "}\n";
  }
  return text;
}

TEST(SimConfigYaml, AnAliasBombIsRefusedNotExpanded) {
  for (const char* leaf : {"{a: 1, b: 2}", "{}"}) {
    const std::string e = loadError(aliasBomb(leaf));
    EXPECT_NE(e.find("c.yaml:"), std::string::npos) << e;
    EXPECT_NE(e.find("more than 1000 settings"), std::string::npos) << e;
  }
}

TEST(SimConfigYaml, AnAliasInsideItselfIsRefused) {
  // Found by the config_yaml fuzz target: a stack overflow, flattening without end.
  const std::string e = loadError("e0: &e0 {}\ne2: &e2 {k0: *e2, k1: *e0}\n");
  EXPECT_NE(e.find("c.yaml:2: settings nested more than 8 levels deep under 'e2'"),
            std::string::npos)
      << e;
}

TEST(SimConfigYaml, KeysMustBeNames) {
  EXPECT_NE(loadError("? [robot, radius_m]\n: 0.3\n").find("c.yaml:1: expected a setting name"),
            std::string::npos);
  EXPECT_NE(loadError("robot:\n  ? {a: 1}\n  : 2\n").find("c.yaml:2: expected a setting name"),
            std::string::npos);
}

TEST(SimConfigYaml, PrintedConfigLoadsBackWithWholeNumbers) {
  SimConfig config;
  applySettings(config, {"sim.time_limit_s=120", "scanner.max_range_m=30", "robot.radius_m=0.3"});
  const std::string yaml = configToYaml(config);
  EXPECT_NE(yaml.find("time_limit_s: 120  #"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("max_range_m: 30  #"), std::string::npos) << yaml;
  SimConfig back;
  loadConfigYaml(back, yaml, "printed");
  EXPECT_EQ(configEntries(back), configEntries(config));
}

TEST(SimConfigSet, LimitsInMessagesAreWrittenOut) {
  SimConfig config;
  try {
    applySettings(config, {"sim.time_limit_s=1e9"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("[0.001, 10000000]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace exsim
