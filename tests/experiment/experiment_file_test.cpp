// Experiment files at the edges (what the experiment fuzz target found).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "experiment/experiment.h"
#include "grid/error.h"
#include "support/temp_dir.h"

namespace exsim {
namespace {

TEST(ExperimentFile, AMapNameTooLongForTheFileSystemIsAnInputError) {
  exsim_test::TempDir dir("exsim_experiment_file");
  const std::string path = dir.file("e.yaml");
  // fs::exists threw filesystem_error (ENAMETOOLONG) out of loadExperiment.
  std::ofstream(path) << "maps: [" << std::string(5000, 'x')
                      << "]\nstarts: 1\nseed: 1\nstrategies: [ssrg]\n";
  try {
    loadExperiment(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("e.yaml:1: maps: 'xxx"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("neither a bundled map"), std::string::npos);
  }
}

}  // namespace
}  // namespace exsim
