#include "experiment/experiment_reading.h"

#include <cmath>
#include <filesystem>

#include "experiment/run_output.h"
#include "experiment/text_format.h"
#include "grid/error.h"

namespace exsim {

namespace fs = std::filesystem;

bool isCompleteRun(const RunResult& r) {
  return r.status == RunStatus::Complete || r.status == RunStatus::Finished;
}

PathShape pathShape(const std::vector<TrajectorySample>& trajectory, double path_length_m) {
  double turn = 0.0, chord = 0.0, turn_moving = 0.0, dist_moving = 0.0;
  for (std::size_t i = 1; i < trajectory.size(); ++i) {
    const Pose2& p = trajectory[i - 1].pose;
    const Pose2& q = trajectory[i].pose;
    const double ds = std::hypot(q.x - p.x, q.y - p.y);
    const double dth = std::abs(wrapAngle(q.theta - p.theta));
    turn += dth;
    chord += ds;
    // A sample pair that moved less than a micrometre is a turn on the spot (or a stop).
    if (ds > 1e-6) {
      turn_moving += dth;
      dist_moving += ds;
    }
  }
  PathShape s;
  const double length = path_length_m > 0.0 ? path_length_m : chord;
  s.heading_change_per_m = length > 0.0 ? turn / length : 0.0;
  s.mean_abs_curvature_per_m = dist_moving > 0.0 ? turn_moving / dist_moving : 0.0;
  return s;
}

ExperimentResults readExperimentResults(const ExperimentSpec& spec, const std::string& dir,
                                        const ResultsReadOptions& options) {
  ExperimentResults out;
  out.dir = dir;
  out.spec = spec;
  auto add = [&](ExperimentRecord rec, bool keep_trajectory) {
    RunResult r = readRunResult(rec.dir, true);
    out.shapes.push_back(pathShape(r.trajectory, r.metrics.path_length_m));
    if (!keep_trajectory) {
      r.trajectory.clear();
      r.trajectory.shrink_to_fit();
    }
    if (!options.timelines) r.timeline.clear();
    rec.result = std::move(r);
    out.records.push_back(std::move(rec));
  };
  for (const ExperimentRun& run : enumerateRuns(spec)) {
    ExperimentRecord rec;
    rec.run = run;
    rec.dir = (fs::path(dir) / "runs" / runDirName(run)).string();
    if (!fs::exists(rec.dir + "/run.json")) {
      out.missing.push_back(rec.dir);
      continue;
    }
    try {
      add(std::move(rec), run.start_index == options.trajectory_start);
    } catch (const std::exception&) {
      // An unreadable run directory counts as not run; the report lists it.
      out.missing.push_back((fs::path(dir) / "runs" / runDirName(run)).string());
    }
  }
  for (const std::string& d : spec.operator_runs) {
    ExperimentRecord rec;
    rec.dir = d;
    rec.run.index = out.records.size();
    rec.run.start_index = -1;
    rec.run.map_index = spec.maps.size();  // no map of the spec, unless matched below
    const RunResult head = readRunResult(d, false);
    rec.run.map = head.map;
    rec.run.strategy = head.strategy;
    for (std::size_t m = 0; m < spec.maps.size(); ++m) {
      if (mapStemOf(spec.maps[m]) == head.map || spec.maps[m] == head.map) {
        rec.run.map_index = m;
        rec.run.map = spec.maps[m];
      }
    }
    add(std::move(rec), options.trajectory_start >= 0);
  }
  return out;
}

ExperimentResults loadExperimentResults(const std::string& dir, const ResultsReadOptions& options) {
  const std::string file = (fs::path(dir) / "experiment.yaml").string();
  if (!fs::exists(file)) {
    throw InputError(file + ": missing; is this a directory written by exsim bench (--out DIR)?");
  }
  return readExperimentResults(loadExperiment(file), dir, options);
}

ExperimentResults variantResults(const ExperimentResults& res, std::size_t index) {
  ExperimentResults out;
  out.dir = res.dir;
  out.spec = res.spec;
  if (index < res.spec.variants.size()) {
    out.spec.config = res.spec.variants[index].config;
    out.spec.variants = {res.spec.variants[index]};
  }
  for (std::size_t i = 0; i < res.records.size(); ++i) {
    const ExperimentRecord& r = res.records[i];
    // Operator runs (start -1) belong to every variant's view: the human baseline.
    if (r.run.start_index >= 0 && r.run.variant_index != index) continue;
    out.records.push_back(r);
    out.records.back().run.variant_index = 0;
    out.shapes.push_back(i < res.shapes.size() ? res.shapes[i] : PathShape{});
  }
  const std::string tag = index < res.spec.variants.size() && !res.spec.variants[index].name.empty()
                              ? "__" + res.spec.variants[index].name + "__"
                              : std::string();
  for (const auto& m : res.missing) {
    if (tag.empty() || m.find(tag) != std::string::npos) out.missing.push_back(m);
  }
  return out;
}

StatusCounts countStatuses(const std::vector<ExperimentRecord>& records) {
  StatusCounts c;
  for (const auto& r : records) {
    switch (r.result.status) {
      case RunStatus::Complete:
        ++c.complete;
        break;
      case RunStatus::Timeout:
        ++c.timeout;
        break;
      case RunStatus::Stuck:
        ++c.stuck;
        break;
      case RunStatus::Finished:
        ++c.finished;
        break;
      default:
        ++c.other;
    }
  }
  return c;
}

}  // namespace exsim
