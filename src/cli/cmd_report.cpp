#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>

#include "cli/commands.h"
#include "experiment/report.h"
#include "grid/error.h"
#include "render/figures.h"
#include "render/video.h"

namespace exsim::cli {

namespace fs = std::filesystem;

void addReportCommands(CLI::App& app) {
  struct ReportArgs {
    std::string dir;
    bool no_figures = false;
    double alpha = 0.05;
    double tolerance = 0.10;
  };
  auto a = std::make_shared<ReportArgs>();
  CLI::App* report = app.add_subcommand(
      "report", "Write DIR/report.md (tables, figures, the paper's findings tested) for a bench");
  report->add_option("DIR", a->dir, "Directory written by exsim bench --out")->required();
  report->add_flag("--no-figures", a->no_figures,
                   "Do not redraw DIR/figures/ (link the ones already there)");
  report->add_option("--alpha", a->alpha, "Significance level of the sign tests (default 0.05)")
      ->check(CLI::Range(1e-9, 0.5));
  report
      ->add_option("--similar", a->tolerance,
                   "Relative difference still counted as similar (default 0.10)")
      ->check(CLI::Range(0.0, 10.0));
  report->callback([a] {
    if (!fs::is_directory(a->dir)) throw InputError(a->dir + ": not a directory");
    const ExperimentResults results = loadExperimentResults(a->dir);
    std::vector<std::string> figures;
    const fs::path fig_dir = fs::path(a->dir) / "figures";
    if (!a->no_figures) {
      figures = writeExperimentFigures(results, fig_dir.string(), {}, a->dir);
    } else if (fs::is_directory(fig_dir)) {
      // A variant's figures lie in figures/<variant>/.
      for (const auto& e : fs::recursive_directory_iterator(fig_dir)) {
        const auto ext = e.path().extension();
        if (ext == ".png" || ext == ".svg")
          figures.push_back(fs::relative(e.path(), a->dir).string());
      }
    }
    // One order either way, so that the report is the same whether it drew its figures or
    // found them.
    std::sort(figures.begin(), figures.end());
    VerdictRule rule;
    rule.alpha = a->alpha;
    rule.similar_tolerance = a->tolerance;
    const std::string path = writeReport(results, figures, rule);
    std::cout << "exsim: wrote " << path << " (" << figures.size() << " figure files "
              << (a->no_figures ? "linked" : "drawn") << ")\n";
  });

  struct VideoArgs {
    std::string run_dir, out;
    VideoOptions options;
  };
  auto v = std::make_shared<VideoArgs>();
  CLI::App* render = app.add_subcommand("render", "Render a recorded run");
  render->require_subcommand(1);
  CLI::App* video = render->add_subcommand(
      "video", "Replay a run directory deterministically and encode it as an MP4 (ffmpeg)");
  video->add_option("RUN_DIR", v->run_dir, "A run directory (exsim run --out, or DIR/runs/<run>)")
      ->required();
  video->add_option("--out", v->out, "The MP4 file to write")->required();
  video->add_option("--fps", v->options.fps, "Frames per second (default 30)");
  video->add_option("--speed", v->options.speed, "Simulated seconds per video second (default 10)");
  video->add_option("--size", v->options.size_px,
                    "Longer side of the frame in pixels (default 720)");
  video->add_option("--map", v->options.map,
                    "Map file to load, when run.json names a map file that cannot be found");
  video->callback([v] {
    const VideoResult r = renderRunVideo(v->run_dir, v->out, v->options);
    std::cout << "exsim: wrote " << v->out << ": " << r.frames << " frames of " << r.width << "x"
              << r.height << " (" << r.codec << "), replay path length " << r.path_length_m
              << " m matches the recording\n";
  });
}

}  // namespace exsim::cli
