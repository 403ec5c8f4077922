#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "experiment/experiment.h"
#include "experiment/report.h"
#include "experiment/run_output.h"
#include "grid/error.h"
#include "render/figures.h"

namespace exsim::cli {

namespace {

std::string clock(double s) {
  char buf[32];
  const int t = static_cast<int>(s + 0.5);
  std::snprintf(buf, sizeof buf, "%02d:%02d:%02d", t / 3600, (t / 60) % 60, t % 60);
  return buf;
}

// A bench killed mid-write leaves temporary files ("run.json.tmp.<pid>.<thread>",
// "coverage.png.tmp") behind; --resume removes them from the places a bench writes (DIR,
// DIR/figures, DIR/runs/*), so that nothing half-written lies among the results.
void removeStaleTemporaries(const std::string& out) {
  namespace fs = std::filesystem;
  auto is_temporary = [](const fs::path& p) {
    const std::string name = p.filename().string();
    return name.find(".tmp.") != std::string::npos ||
           (name.size() > 4 && name.compare(name.size() - 4, 4, ".tmp") == 0);
  };
  std::error_code ec;
  std::vector<fs::path> dirs = {out, fs::path(out) / "figures"};
  for (auto it = fs::directory_iterator(fs::path(out) / "runs", ec);
       !ec && it != fs::directory_iterator(); it.increment(ec)) {
    if (it->is_directory(ec)) dirs.push_back(it->path());
  }
  std::vector<fs::path> stale;
  for (const auto& d : dirs) {
    for (auto it = fs::directory_iterator(d, ec); !ec && it != fs::directory_iterator();
         it.increment(ec)) {
      if (it->is_regular_file(ec) && is_temporary(it->path())) stale.push_back(it->path());
    }
    ec.clear();
  }
  for (const auto& p : stale) fs::remove(p, ec);
}

}  // namespace

void addBenchCommands(CLI::App& app) {
  struct Args {
    std::string file, out;
    int jobs = 0;
    bool resume = false;
    bool no_figures = false;
    bool no_reference = false;
    std::string shard;
  };
  auto a = std::make_shared<Args>();
  CLI::App* bench = app.add_subcommand(
      "bench", "Run an experiment: maps x random starts x strategies, in parallel");
  bench->add_option("FILE", a->file, "Experiment YAML (maps, starts, seed, strategies, ...)")
      ->required();
  bench->add_option("--jobs,-j", a->jobs, "Worker threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  bench->add_option("--out", a->out, "Output directory (default: results/<file stem>)");
  bench->add_flag("--resume", a->resume,
                  "Skip runs already finished in --out (after an interrupted bench)");
  bench->add_flag("--no-figures", a->no_figures, "Do not draw DIR/figures/ after the runs");
  bench->add_flag("--no-reference", a->no_reference,
                  "Do not compute the reference tours (no competitive ratios; faster)");
  bench->add_option("--shard", a->shard,
                    "Run only shard I of N (I/N, 0 <= I < N; a slice balanced by map area) and "
                    "write DIR/shard.json; exsim merge joins the shards (figures are drawn then)");
  bench->callback([a] {
    std::optional<ShardSpec> shard;
    if (!a->shard.empty()) shard = parseShard(a->shard);
    const ExperimentSpec spec = loadExperiment(a->file);
    const std::string out =
        a->out.empty() ? "results/" + std::filesystem::path(a->file).stem().string() : a->out;
    // The experiment file travels with the results, so that exsim report can rebuild from DIR.
    {
      std::ifstream in(a->file);
      std::stringstream text;
      text << in.rdbuf();
      writeFileAtomically((std::filesystem::path(out) / "experiment.yaml").string(),
                          experimentFileCopy(spec, text.str()));
    }
    if (a->resume) removeStaleTemporaries(out);
    BenchOptions options;
    options.jobs = a->jobs;
    options.resume = a->resume;
    options.reference = !a->no_reference;
    options.shard = shard;
    const bool tty = isatty(STDERR_FILENO) != 0;
    const auto t0 = std::chrono::steady_clock::now();
    options.on_progress = [tty, t0](std::size_t done, std::size_t total,
                                    const ExperimentRecord& rec) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double eta =
          done > 0 ? elapsed / static_cast<double>(done) * static_cast<double>(total - done) : 0.0;
      if (tty) {
        const int width = 30;
        const int filled =
            static_cast<int>(width * static_cast<double>(done) / static_cast<double>(total));
        std::fprintf(stderr, "\r[%s%s] %zu/%zu  elapsed %s  ETA %s ",
                     std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(),
                     done, total, clock(elapsed).c_str(), clock(eta).c_str());
        if (done == total) std::fprintf(stderr, "\n");
      } else {
        std::fprintf(stderr,
                     "run %zu/%zu done: %s %s start %d %s (%.1f s wall), elapsed %s, ETA %s\n",
                     done, total, rec.run.map.c_str(), rec.run.strategy.c_str(),
                     rec.run.start_index, runStatusName(rec.result.status),
                     rec.result.metrics.wall_s, clock(elapsed).c_str(), clock(eta).c_str());
      }
      std::fflush(stderr);
    };
    const auto records = runExperiment(spec, out, options);
    std::cout << summaryTable(summarize(spec, records));
    std::cout << "exsim: wrote " << out << "/runs.csv and " << out << "/summary.csv";
    if (shard) {
      std::cout << " of shard " << shard->index << "/" << shard->count << " (" << records.size()
                << " runs) and " << out << "/shard.json\n";
      return;
    }
    std::cout << "\n";
    if (!a->no_figures) {
      const auto figures =
          writeExperimentFigures(readExperimentResults(spec, out), out + "/figures");
      std::cout << "exsim: wrote " << figures.size() << " figure files to " << out
                << "/figures (exsim report " << out << " writes the report)\n";
    }
  });

  struct MergeArgs {
    std::string out;
    std::vector<std::string> dirs;
    bool no_figures = false;
  };
  auto m = std::make_shared<MergeArgs>();
  CLI::App* merge = app.add_subcommand(
      "merge", "Join the shards of a sharded bench (exsim bench --shard I/N) into one directory");
  merge->add_option("OUT", m->out, "Output directory (as exsim bench --out would write)")
      ->required();
  merge->add_option("DIR", m->dirs, "The shard directories, one per shard")->required();
  merge->add_flag("--no-figures", m->no_figures, "Do not draw OUT/figures/ after the merge");
  merge->callback([m] {
    // A merge that does not add up exits 2 naming the runs; nothing is written before that.
    const MergeResult merged = mergeShards(m->out, m->dirs);
    std::cout << summaryTable(summarize(merged.spec, merged.records));
    std::cout << "exsim: merged " << merged.records.size() << " runs from " << m->dirs.size()
              << " shards into " << m->out << "/runs.csv and " << m->out << "/summary.csv\n";
    if (!m->no_figures) {
      const auto figures =
          writeExperimentFigures(readExperimentResults(merged.spec, m->out), m->out + "/figures");
      std::cout << "exsim: wrote " << figures.size() << " figure files to " << m->out
                << "/figures (exsim report " << m->out << " writes the report)\n";
    }
  });
}

}  // namespace exsim::cli
