#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "grid/bundled_maps.h"
#include "grid/error.h"
#include "grid/format_number.h"
#include "grid/map_generators.h"
#include "grid/map_io.h"
#include "render/image.h"

namespace exsim::cli {

namespace {

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// Prints rows as columns padded to their widest cell, two spaces apart.
void printTable(std::ostream& os, const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width;
  for (const auto& r : rows) {
    width.resize(std::max(width.size(), r.size()), 0);
    for (std::size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
  }
  for (const auto& r : rows) {
    std::string line;
    for (std::size_t c = 0; c < r.size(); ++c) {
      line += r[c];
      if (c + 1 < r.size()) line += std::string(width[c] - r[c].size() + 2, ' ');
    }
    os << line << "\n";
  }
}

void listMaps() {
  std::vector<std::vector<std::string>> rows{
      {"NAME", "KIND", "SIZE (m)", "RESOLUTION (m)", "CELLS", "SOURCE"}};
  for (const auto& m : bundledMaps()) {
    rows.push_back({m.name, m.kind, fixed(m.width_m, 2) + " x " + fixed(m.height_m, 2),
                    formatNumber(m.resolution_m), std::to_string(m.cells), m.source});
  }
  printTable(std::cout, rows);
}

struct GenerateArgs {
  std::string kind;
  std::uint64_t seed = 0;
  std::string out;
  double resolution_m = 0.0;
};

void generate(const GenerateArgs& a) {
  const MapKind kind = parseMapKind(a.kind);
  RawMap raw;
  raw.cells = generateMap(kind, a.seed, a.resolution_m);
  raw.geometry = raw.cells.geometry();
  saveRosMap(a.out, raw);
  std::cout << "wrote " << a.out << ".yaml and " << a.out << ".pgm: " << a.kind << " seed "
            << a.seed << ", " << raw.geometry.width << " x " << raw.geometry.height << " cells at "
            << formatNumber(raw.geometry.resolution) << " m ("
            << formatNumber(raw.geometry.widthM()) << " x " << formatNumber(raw.geometry.heightM())
            << " m)\n";
}

struct ShowArgs {
  std::string map;
  std::string out;
  double resolution_m = 0.0;
  double image_resolution_m = 0.0;
  std::string unknown_as = "occupied";
  int max_side = 2000;
};

void show(const ShowArgs& a) {
  MapLoadOptions opt;
  opt.resolution_m = a.resolution_m;
  opt.image_resolution_m = a.image_resolution_m;
  opt.unknown_as = a.unknown_as == "free" ? UnknownAs::Free : UnknownAs::Occupied;
  const LoadedMap m = loadMap(a.map, opt);
  double cells_per_pixel = 1.0;
  const RgbImage img = drawStateGrid(m.truth, a.max_side, &cells_per_pixel);
  writePng(a.out, img);
  std::size_t free_cells = 0;
  for (std::size_t i = 0; i < m.truth.size(); ++i) free_cells += m.truth[i] == CellState::Free;
  const GridGeometry& g = m.truth.geometry();
  std::cout << m.name << " (" << m.kind << "): " << g.width << " x " << g.height << " cells at "
            << formatNumber(g.resolution) << " m (" << fixed(g.widthM(), 2) << " x "
            << fixed(g.heightM(), 2) << " m), " << free_cells << " free, "
            << (m.truth.size() - free_cells) << " occupied -> " << a.out << " (" << img.width()
            << " x " << img.height() << " px, " << formatNumber(cells_per_pixel)
            << " cells per pixel)\n";
}

struct ConvertArgs {
  std::string map;
  std::string out;
  double resolution_m = 0.0;
  double image_resolution_m = 0.0;
  std::string unknown_as = "occupied";
};

// Writes any map's ground truth, resampled, in ROS form: how a map at another resolution (a
// user's 0.5 m outdoor map, say) is made from a bundled one for tests and experiments.
void convert(const ConvertArgs& a) {
  MapLoadOptions opt;
  opt.resolution_m = a.resolution_m;
  opt.image_resolution_m = a.image_resolution_m;
  opt.unknown_as = a.unknown_as == "free" ? UnknownAs::Free : UnknownAs::Occupied;
  const LoadedMap m = loadMap(a.map, opt);
  RawMap raw;
  raw.geometry = m.truth.geometry();
  raw.cells = Grid<CellState>(raw.geometry, CellState::Occupied);
  for (std::size_t i = 0; i < m.truth.size(); ++i) raw.cells[i] = m.truth[i];
  saveRosMap(a.out, raw);
  const GridGeometry& g = raw.geometry;
  std::cout << "wrote " << a.out << ".yaml and " << a.out << ".pgm: " << m.name << ", " << g.width
            << " x " << g.height << " cells at " << formatNumber(g.resolution) << " m\n";
}

}  // namespace

void addMapCommands(CLI::App& app) {
  auto* maps = app.add_subcommand(
      "maps", "List the bundled maps: name, kind, size, resolution, cells and source");
  maps->callback(listMaps);

  auto* map = app.add_subcommand("map", "Generate a map, convert any map, or render it to PNG");
  map->require_subcommand(1);

  auto g = std::make_shared<GenerateArgs>();
  auto* gen = map->add_subcommand(
      "generate",
      "Generate a map of one of the paper's kinds from a seed and write it in ROS map_server "
      "form (PREFIX.yaml + PREFIX.pgm)");
  gen->add_option("kind", g->kind,
                  "simple, office-empty, office-cluttered, campus-roads or campus-buildings")
      ->required();
  gen->add_option("--seed", g->seed, "Seed: the same seed gives the same map on every machine")
      ->required();
  gen->add_option("--out", g->out, "Output prefix: writes PREFIX.yaml and PREFIX.pgm")->required();
  gen->add_option("--resolution", g->resolution_m,
                  "Cell size in metres (default 0.01 indoor, 0.05 for campus-*)");
  gen->callback([g] { generate(*g); });

  auto s = std::make_shared<ShowArgs>();
  auto* sh = map->add_subcommand(
      "show",
      "Load a map (bundled name, ROS .yaml, .png/.pgm image or HouseExpo .json) and "
      "render its ground truth to PNG (free white, occupied black)");
  sh->add_option("map", s->map, "Bundled map name (see 'exsim maps') or map file path")->required();
  sh->add_option("--out", s->out, "Output PNG file")->required();
  sh->add_option("--resolution", s->resolution_m,
                 "Resample to this cell size in metres (default: the map's own; coarser = "
                 "occupied wins)");
  sh->add_option("--image-resolution", s->image_resolution_m,
                 "Metres per pixel of a plain .png/.pgm image (required for those); "
                 "rasterisation cell size of a HouseExpo .json (default 0.01)");
  sh->add_option("--unknown-as", s->unknown_as,
                 "What unknown pixels become in the ground truth (default occupied)")
      ->check(CLI::IsMember({"free", "occupied"}));
  sh->add_option("--max-side", s->max_side, "Largest image side in pixels (default 2000)")
      ->check(CLI::Range(16, 20000));
  sh->callback([s] { show(*s); });

  auto c = std::make_shared<ConvertArgs>();
  auto* cv = map->add_subcommand(
      "convert",
      "Load a map, resample it and write its ground truth in ROS map_server form "
      "(PREFIX.yaml + PREFIX.pgm)");
  cv->add_option("map", c->map, "Bundled map name (see 'exsim maps') or map file path")->required();
  cv->add_option("--out", c->out, "Output prefix: writes PREFIX.yaml and PREFIX.pgm")->required();
  cv->add_option("--resolution", c->resolution_m,
                 "Resample to this cell size in metres (default: the map's own; coarser = "
                 "occupied wins)");
  cv->add_option("--image-resolution", c->image_resolution_m,
                 "Metres per pixel of a plain .png/.pgm image (required for those); "
                 "rasterisation cell size of a HouseExpo .json (default 0.01)");
  cv->add_option("--unknown-as", c->unknown_as,
                 "What unknown pixels become in the ground truth (default occupied)")
      ->check(CLI::IsMember({"free", "occupied"}));
  cv->callback([c] { convert(*c); });
}

}  // namespace exsim::cli
