// Golden hashes (as Box2D keeps them): the run.json of the paper's four strategies, wall-clock
// fields aside, and its events, hashed at fixed seeds; and the bytes of every generated map
// kind. A change meant to keep results identical must leave these hashes as they are; a change
// that moves one updates it in the same commit and says why.
//
// On a mismatch the test prints the new hash; the table below is the only place to edit.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "experiment/run_output.h"
#include "experiment/single_run.h"
#include "grid/map_generators.h"

namespace exsim {
namespace {

// FNV-1a, 64 bits: stable across compilers and platforms (std::hash is not).
std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h = 14695981039346656037ull) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

std::string hex(std::uint64_t h) {
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// What a run's golden hash covers: run.json minus the wall-clock fields, then every event.
std::string runDigest(const RunResult& r) {
  nlohmann::json j = nlohmann::json::parse(runResultJson(r, nullptr, -1));
  for (const char* wall : {"planning_wall_s", "wall_s", "real_time_factor"}) j.erase(wall);
  std::string s = j.dump();
  for (const RunEvent& e : r.events) {
    char t[32];
    std::snprintf(t, sizeof t, "%.17g", e.t);
    s.append("\n").append(t).append(",").append(e.kind).append(",").append(e.detail);
  }
  return s;
}

struct GoldenRun {
  const char* map;
  const char* strategy;
  std::uint64_t seed;
  const char* hash;
};

// The paper's four strategies at the maps' own resolution (1 cm), default config.
constexpr GoldenRun kGoldenRuns[] = {
    {"simple", "ssrg", 1, "5f14b7debc02fac2"},
    {"simple", "srg", 1, "4740745d049317fc"},
    {"simple", "crs", 1, "6a45703ec6851bb5"},
    {"simple", "cr", 1, "4efb9faab5aca730"},
    {"simple", "ssrg", 2, "4007c116d8689772"},
    {"simple", "srg", 2, "8119d5c3e6c37881"},
    {"simple", "crs", 2, "d946ff6f055159fc"},
    {"simple", "cr", 2, "4010b565478d2071"},
    {"simple", "ssrg", 3, "1b8e377ee007e6c6"},
    {"simple", "srg", 3, "335639099d55ca1f"},
    {"simple", "crs", 3, "c6c5998c047e116f"},
    {"simple", "cr", 3, "95adb51ca1178425"},
    {"office-cluttered", "ssrg", 1, "5985d84d62996bbb"},
    {"office-cluttered", "srg", 1, "0124113f5e1aaca1"},
    {"office-cluttered", "crs", 1, "58d2ed3ad3beaa7b"},
    {"office-cluttered", "cr", 1, "42b5d3cc5d98dc77"},
    {"office-cluttered", "ssrg", 2, "bd39f4ebfc991400"},
    {"office-cluttered", "srg", 2, "b56de07178311abf"},
    {"office-cluttered", "crs", 2, "892d589a22b98459"},
    {"office-cluttered", "cr", 2, "e92f635677e4c1f9"},
    {"office-cluttered", "ssrg", 3, "6a0b0e2faba5b44f"},
    {"office-cluttered", "srg", 3, "0291032f9e44c6be"},
    {"office-cluttered", "crs", 3, "a1bf92cb4f30f7e1"},
    {"office-cluttered", "cr", 3, "bba4328ee7dcc57d"},
};

std::shared_ptr<const World> goldenWorld(const std::string& name) {
  static std::map<std::string, std::shared_ptr<const World>> cache;
  auto& w = cache[name];
  if (!w) w = loadWorld(name, MapOptions{});
  return w;
}

class GoldenRuns : public testing::TestWithParam<GoldenRun> {};

TEST_P(GoldenRuns, RunHashIsUnchanged) {
  const GoldenRun& g = GetParam();
#ifdef EXSIM_SANITIZED
  // The sanitizer build is ~10x slower: it checks the seed-1 runs (the same hashes as the
  // release build, so the two builds agree) and leaves the rest to the release build.
  if (g.seed != 1) GTEST_SKIP() << "release build only";
#endif
  SimConfig config;
  auto world = goldenWorld(g.map);
  const Pose2 start = startForSeed(*world, config, g.seed);
  RecordOptions record;
  record.trajectory = false;
  RunResult r = runExploration(world, config, g.strategy, start, record);
  r.has_seed = true;
  r.seed = g.seed;
  const std::string digest = runDigest(r);
  const std::string h = hex(fnv1a(digest.data(), digest.size()));
  EXPECT_EQ(h, g.hash) << g.map << " " << g.strategy << " seed " << g.seed
                       << ": the run changed; if that is intended, put the new hash " << h
                       << " in kGoldenRuns and say why in the commit";
}

std::string goldenName(const testing::TestParamInfo<GoldenRun>& info) {
  std::string n = std::string(info.param.map) + "_" + info.param.strategy + "_" +
                  std::to_string(info.param.seed);
  for (char& c : n) {
    if (c == '-') c = '_';
  }
  return n;
}

INSTANTIATE_TEST_SUITE_P(PaperStrategies, GoldenRuns, testing::ValuesIn(kGoldenRuns), goldenName);

struct GoldenMap {
  const char* kind;
  std::uint64_t seed;
  const char* hash;
};

// Each generated kind at its default resolution, for two seeds.
constexpr GoldenMap kGoldenMaps[] = {
    {"simple", 1, "059b8196a508a30b"},           {"simple", 7, "242fdcc48ad4536f"},
    {"office-empty", 1, "226c513e79f21667"},     {"office-empty", 7, "3f8b8b7a45b67b05"},
    {"office-cluttered", 1, "0a91ff4cad382438"}, {"office-cluttered", 7, "30ae1bd9810b661e"},
    {"campus-roads", 1, "63d1489ffe753423"},     {"campus-roads", 7, "62964c32de004e04"},
    {"campus-buildings", 1, "f687689c26066f3d"}, {"campus-buildings", 7, "3e2f10727ac31c2c"},
};

class GoldenMaps : public testing::TestWithParam<GoldenMap> {};

TEST_P(GoldenMaps, GeneratedBytesAreUnchanged) {
  const GoldenMap& g = GetParam();
  const TruthMap truth = generateMap(parseMapKind(g.kind), g.seed);
  const GridGeometry& geo = truth.geometry();
  std::uint64_t h = fnv1a(&geo.width, sizeof geo.width);
  h = fnv1a(&geo.height, sizeof geo.height, h);
  h = fnv1a(truth.data().data(), truth.size() * sizeof(truth.data()[0]), h);
  EXPECT_EQ(hex(h), g.hash) << g.kind << " seed " << g.seed
                            << ": the generated map changed; if intended, put " << hex(h)
                            << " in kGoldenMaps and say why in the commit";
}

std::string mapName(const testing::TestParamInfo<GoldenMap>& info) {
  std::string n = std::string(info.param.kind) + "_" + std::to_string(info.param.seed);
  for (char& c : n) {
    if (c == '-') c = '_';
  }
  return n;
}

INSTANTIATE_TEST_SUITE_P(Generators, GoldenMaps, testing::ValuesIn(kGoldenMaps), mapName);

}  // namespace
}  // namespace exsim
