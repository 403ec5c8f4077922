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
  for (int level = 1; level < 9; ++level) {
    text += "l" + std::to_string(level) + ": &l" + std::to_string(level) + " {";
    for (int k = 0; k < 10; ++k) {
      text += (k ? ", k" : "k") + std::to_string(k) + ": *l" + std::to_string(level - 1);
    }
    text += "}\n";
  }
  return text;
}

TEST(SimConfigYaml, AnAliasBombIsRefusedNotExpanded) {
  for (const char* leaf : {"{a: 1, b: 2}", "{}"}) {
    const std::string e = loadError(aliasBomb(leaf));
    EXPECT_NE(e.find("c.yaml:"), std::string::npos) << e;
    EXPECT_NE(e.find("more than 10000 settings"), std::string::npos) << e;
  }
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
