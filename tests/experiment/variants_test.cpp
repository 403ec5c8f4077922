// Variants (several models of the robot in one experiment, issue 17 section 3) and the
// experiment file's own claims: parsing, the run list, what variants share, and the tables
// and report they produce.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "experiment/experiment.h"
#include "experiment/report.h"
#include "grid/error.h"
#include "support/file_io.h"
#include "support/temp_dir.h"

namespace exsim {
namespace {

namespace fs = std::filesystem;
using exsim_test::readFile;
using exsim_test::TempDir;
using exsim_test::writeFile;

const char* kHead = "maps: [simple]\nstarts: 2\nseed: 3\nstrategies: [ssrg, cr]\n";

std::string expectInputError(const std::string& text) {
  TempDir dir("exsim_variants");
  writeFile(dir.file("e.yaml"), text);
  try {
    loadExperiment(dir.file("e.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

TEST(Variants, EachVariantIsTheConfigWithItsSettingsAndRunsTheSameStarts) {
  TempDir dir("exsim_variants");
  writeFile(dir.file("e.yaml"), std::string(kHead) +
                                    "scanner:\n  max_range_m: 20\nvariants:\n"
                                    "  - name: safe\n    set: [guard.enabled=true]\n"
                                    "  - name: paper\n    set: [guard.enabled=false]\n"
                                    "  - name: short\n    set: [scanner.max_range_m=10]\n");
  const ExperimentSpec spec = loadExperiment(dir.file("e.yaml"));
  ASSERT_EQ(spec.variants.size(), 3u);
  EXPECT_TRUE(spec.namedVariants());
  EXPECT_TRUE(spec.variants[0].config.guard.enabled);
  EXPECT_FALSE(spec.variants[1].config.guard.enabled);
  EXPECT_DOUBLE_EQ(spec.variants[1].config.scanner.max_range_m, 20.0);  // the file's own
  EXPECT_DOUBLE_EQ(spec.variants[2].config.scanner.max_range_m, 10.0);
  EXPECT_EQ(spec.variants[2].set, std::vector<std::string>{"scanner.max_range_m=10"});

  // Map, start, variant, strategy; every variant from the same seeds.
  const auto runs = enumerateRuns(spec);
  ASSERT_EQ(runs.size(), 1u * 2 * 3 * 2);
  EXPECT_EQ(runDirName(runs[0]), "simple__safe__ssrg__000");
  EXPECT_EQ(runDirName(runs[3]), "simple__paper__cr__000");
  EXPECT_EQ(runDirName(runs[6]), "simple__safe__ssrg__001");
  std::set<std::uint64_t> seeds_of_start0;
  for (const auto& r : runs) {
    if (r.start_index == 0) seeds_of_start0.insert(r.seed);
  }
  EXPECT_EQ(seeds_of_start0.size(), 1u);
  std::set<std::string> names;
  for (const auto& r : runs) names.insert(runDirName(r));
  EXPECT_EQ(names.size(), runs.size());
  EXPECT_EQ(referenceFileName(runs[3]), "simple__paper__000.json");
}

TEST(Variants, AFileWithoutVariantsKeepsItsRunsAndHash) {
  TempDir dir("exsim_variants");
  writeFile(dir.file("a.yaml"), kHead);
  writeFile(dir.file("b.yaml"), std::string(kHead) + "variants:\n  - name: only\n");
  const ExperimentSpec a = loadExperiment(dir.file("a.yaml"));
  const ExperimentSpec b = loadExperiment(dir.file("b.yaml"));
  ASSERT_EQ(a.variants.size(), 1u);
  EXPECT_FALSE(a.namedVariants());
  EXPECT_EQ(runDirName(enumerateRuns(a)[1]), "simple__cr__000");
  EXPECT_EQ(referenceFileName(enumerateRuns(a)[1]), "simple__000.json");
  // The hash of a file without variants is the one it had before variants existed (shards
  // written then still merge); naming a variant changes the runs, and so the hash.
  EXPECT_NE(experimentHash(a), experimentHash(b));
  EXPECT_EQ(runDirName(enumerateRuns(b)[1]), "simple__only__cr__000");
}

TEST(Variants, BadVariantsNameTheFileLineAndWhatWasExpected) {
  const std::string head = kHead;
  EXPECT_NE(expectInputError(head + "variants: []\n").find("e.yaml:5: variants: expected a"),
            std::string::npos);
  EXPECT_NE(expectInputError(head + "variants:\n  - set: [guard.enabled=false]\n")
                .find("variants: missing 'name'"),
            std::string::npos);
  EXPECT_NE(expectInputError(head + "variants:\n  - name: a b\n").find("name 'a b': expected"),
            std::string::npos);
  EXPECT_NE(expectInputError(head + "variants:\n  - name: x__y\n").find("no '__'"),
            std::string::npos);
  EXPECT_NE(expectInputError(head + "variants:\n  - name: a\n  - name: a\n")
                .find("e.yaml:7: variants: two variants are named 'a'"),
            std::string::npos);
  EXPECT_NE(
      expectInputError(head + "variants:\n  - name: a\n    sets: []\n").find("unknown key 'sets'"),
      std::string::npos);
  const std::string bad_key =
      expectInputError(head + "variants:\n  - name: a\n    set: [guard.enabld=false]\n");
  EXPECT_NE(bad_key.find("e.yaml:7"), std::string::npos) << bad_key;
  EXPECT_NE(bad_key.find("guard.enabld"), std::string::npos) << bad_key;
  EXPECT_NE(expectInputError(head + "variants:\n  - name: a\n    set: [guard.enabled]\n")
                .find("expected key=value"),
            std::string::npos);
}

TEST(Claims, TheFileCanAddClaimsAndBadOnesAreNamed) {
  TempDir dir("exsim_variants");
  writeFile(dir.file("e.yaml"), std::string(kHead) +
                                    "claims:\n"
                                    "  - id: quick\n    claim: cr finishes sooner than ssrg\n"
                                    "    test: less\n    metric: exploration_time_s\n"
                                    "    a: [cr]\n    b: [ssrg]\n"
                                    "  - id: busy\n    claim: more contacts without the guard\n"
                                    "    test: discordance\n    metric: contacts\n"
                                    "    other_metric: t90_s\n");
  const ExperimentSpec spec = loadExperiment(dir.file("e.yaml"));
  ASSERT_EQ(spec.claims.size(), 2u);
  EXPECT_EQ(spec.claims[0].test, ClaimTest::Less);
  EXPECT_EQ(spec.claims[0].a, std::vector<std::string>{"cr"});
  EXPECT_EQ(spec.claims[1].other_metric, "t90_s");

  const std::string head = kHead;
  const std::string claim = "claims:\n  - id: x\n    claim: c\n    test: greater\n";
  EXPECT_NE(expectInputError(head + claim + "    a: [srg]\n    b: [ssrg]\n")
                .find("'srg' is not a strategy of this experiment (ssrg, cr)"),
            std::string::npos);
  EXPECT_NE(expectInputError(head + claim + "    metric: speed\n    a: [cr]\n    b: [ssrg]\n")
                .find("e.yaml:9: claims: metric 'speed': expected one of path_length_m"),
            std::string::npos);
  EXPECT_NE(expectInputError(head + claim + "    a: [cr]\n").find("missing 'b'"),
            std::string::npos);
  EXPECT_NE(expectInputError(head + "claims:\n  - id: a1\n    claim: c\n    test: less\n")
                .find("id 'a1' is taken by a paper finding"),
            std::string::npos);
  EXPECT_NE(expectInputError(head + "claims:\n  - id: z\n    claim: c\n    test: bigger\n")
                .find("test 'bigger': expected greater, less"),
            std::string::npos);
  EXPECT_NE(expectInputError(head + "claims:\n  - id: z\n    claim: c\n    test: excess_contrast\n"
                                    "    of: c1\n    contrasts: [{label: s, maps_a: large, "
                                    "maps_b: small}]\n")
                .find("of 'c1': expected the id of an earlier greater or less claim"),
            std::string::npos);
}

// Two variants on a small map: both run from the same starts, the variant that only changes
// the guard shares the world and the reference tour, the tables name the variants and the
// report puts the findings side by side.
TEST(Variants, ABenchRunsEveryVariantAndTheReportComparesThem) {
  TempDir dir("exsim_variants");
  writeFile(dir.file("e.yaml"),
            "maps: [simple]\nstarts: 1\nseed: 3\nstrategies: [ssrg, cr]\nmap:\n  resolution_m: "
            "0.1\nvariants:\n  - name: safe\n    set: [guard.enabled=true]\n  - name: paper\n    "
            "set: [guard.enabled=false]\n");
  const ExperimentSpec spec = loadExperiment(dir.file("e.yaml"));
  BenchOptions options;
  options.jobs = 2;
  BenchStats stats;
  const std::string out = dir.file("out");
  const auto records = runExperiment(spec, out, options, &stats);
  ASSERT_EQ(records.size(), 4u);
  EXPECT_EQ(stats.worlds_loaded, 1u);  // the guard does not change the world
  for (const auto& r : records) {
    EXPECT_TRUE(fs::exists(out + "/runs/" + runDirName(r.run) + "/run.json")) << r.dir;
    EXPECT_TRUE(r.result.reference.has_value());
  }
  // Same start for both variants, and the same tour (one file, named after the first).
  EXPECT_EQ(records[0].result.start.x, records[2].result.start.x);
  EXPECT_EQ(records[0].result.reference->tour_length_m, records[2].result.reference->tour_length_m);
  EXPECT_TRUE(fs::exists(out + "/reference/simple__safe__000.json"));
  EXPECT_FALSE(fs::exists(out + "/reference/simple__paper__000.json"));

  const std::string runs_csv = readFile(out + "/runs.csv");
  EXPECT_EQ(runs_csv.rfind("map,variant,strategy,start_index,", 0), 0u) << runs_csv.substr(0, 80);
  EXPECT_NE(runs_csv.find("\nsimple,paper,cr,0,"), std::string::npos);
  const std::string summary_csv = readFile(out + "/summary.csv");
  EXPECT_EQ(summary_csv.rfind("map,variant,strategy,n,", 0), 0u);
  EXPECT_NE(summary_csv.find("\nsimple,safe,ssrg,1,"), std::string::npos);

  writeFile(out + "/experiment.yaml", readFile(dir.file("e.yaml")));
  const ExperimentResults res = loadExperimentResults(out);
  ASSERT_EQ(res.records.size(), 4u);
  const ExperimentResults paper = variantResults(res, 1);
  ASSERT_EQ(paper.records.size(), 2u);
  EXPECT_EQ(paper.records[0].run.variant, "paper");
  EXPECT_FALSE(paper.spec.config.guard.enabled);
  const std::string md = reportMarkdown(res, {"figures/safe/path_length.png"});
  EXPECT_NE(md.find("## Findings × variants"), std::string::npos);
  EXPECT_NE(md.find("| finding | claim | safe | paper |"), std::string::npos);
  EXPECT_NE(md.find("## Variant paper"), std::string::npos);
  EXPECT_NE(md.find("| paper | `guard.enabled=false` | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("](figures/safe/path_length.png)"), std::string::npos);
  EXPECT_NE(md.find("- **(b)**"), std::string::npos);
}

}  // namespace
}  // namespace exsim
