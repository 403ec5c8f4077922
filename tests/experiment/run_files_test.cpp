// Reading a run directory back (exsim report, bench --resume): bad CSV cells are InputErrors
// naming the file, line and column (a fuzzing finding: std::stod threw out of the reader).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "experiment/experiment.h"
#include "grid/error.h"
#include "support/temp_dir.h"

namespace exsim {
namespace {

const char* kRunJson = R"({"map": "simple", "strategy": "ssrg", "seed": 1,
 "start": {"x": 1, "y": 2, "theta": 0}, "status": "complete", "path_length_m": 3,
 "exploration_time_s": 4, "explored_area_m2": 5, "coverage": 0.5, "stops": 1, "replans": 2,
 "replans_by_reason": {}, "fallbacks": 0, "contacts": 0, "time_stopped_s": 1,
 "time_driving_s": 2, "time_turning_s": 1, "planning_wall_s": 0.1, "wall_s": 0.2})";

struct RunDir {
  exsim_test::TempDir dir{"exsim_run_files"};
  RunDir(const std::string& timeline, const std::string& trajectory,
         const std::string& json = kRunJson) {
    std::ofstream(dir.file("run.json")) << json;
    std::ofstream(dir.file("timeline.csv"))
        << "t,path_length_m,explored_area_m2,coverage,frontier_cells,swept_coverage\n"
        << timeline;
    std::ofstream(dir.file("trajectory.csv")) << "t,x,y,theta,v_l,v_r,mode\n" << trajectory;
  }
  std::string error() const {
    try {
      readRunResult(dir.path().string(), true);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST(RunFiles, ReadsGoodSeriesIncludingCrlf) {
  RunDir d("0.5,0,1.5,0.1,20,0.2\r\n1,0.5,2,0.2,10,0.3\n",
           "0,1,2,0.5,0,0,stopped\n0.1,1.01,2,0.5,0.1,0.1,driving\r\n");
  const RunResult r = readRunResult(d.dir.path().string(), true);
  ASSERT_EQ(r.timeline.size(), 2u);
  EXPECT_DOUBLE_EQ(r.timeline[0].swept_coverage, 0.2);
  EXPECT_EQ(r.timeline[1].frontier_cells, 10u);
  ASSERT_EQ(r.trajectory.size(), 2u);
  EXPECT_EQ(r.trajectory[1].mode, RobotMode::Driving);
  EXPECT_DOUBLE_EQ(r.trajectory[1].pose.x, 1.01);
}

TEST(RunFiles, BadCellsNameFileLineAndColumn) {
  const std::string e1 = RunDir("0.5,0,1.5,0.1,20,0.2\n1,x,2,0.2,10,0.3\n", "").error();
  EXPECT_NE(e1.find("timeline.csv:3: column 2: expected a number, got 'x'"), std::string::npos)
      << e1;
  const std::string e2 = RunDir("0.5,0,1.5,0.1,-3,0.2\n", "").error();
  EXPECT_NE(e2.find("timeline.csv:2: column 5: expected a whole number"), std::string::npos) << e2;
  const std::string e3 = RunDir("", "0,1,2,0.5,0,,stopped\n").error();
  EXPECT_NE(e3.find("trajectory.csv:2: column 6: expected a number, got ''"), std::string::npos)
      << e3;
  const std::string e4 = RunDir("", "0,1,2,1e999,0,0,stopped\n").error();
  EXPECT_NE(e4.find("trajectory.csv:2: column 4"), std::string::npos) << e4;
}

TEST(RunFiles, CountsInRunJsonMustBeWholeNumbersInRange) {
  const auto withField = [](const std::string& from, const std::string& to) {
    std::string json = kRunJson;
    json.replace(json.find(from), from.size(), to);
    return json;
  };
  // A float into an integer field was a plain cast: undefined behaviour (fuzzing).
  const std::string e1 = RunDir("", "", withField("\"seed\": 1", "\"seed\": -2.5")).error();
  EXPECT_NE(e1.find("run.json: 'seed': expected a whole number in [0, 18446744073709551615], got "
                    "-2.5"),
            std::string::npos)
      << e1;
  const std::string e2 = RunDir("", "", withField("\"stops\": 1", "\"stops\": 1e300")).error();
  EXPECT_NE(e2.find("'stops': expected a whole number"), std::string::npos) << e2;
  const std::string e3 = RunDir("", "",
                                withField("\"replans_by_reason\": {}",
                                          "\"replans_by_reason\": {\"goal_reached\": -1e20}"))
                             .error();
  EXPECT_NE(e3.find("'goal_reached': expected a whole number"), std::string::npos) << e3;
}

}  // namespace
}  // namespace exsim
