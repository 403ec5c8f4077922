#include "grid/map_io.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "grid/bundled_maps.h"
#include "grid/error.h"
#include "grid/format_number.h"
#include "grid/map_generators.h"
#include "grid/raster_image.h"

namespace exsim {

namespace {

namespace fs = std::filesystem;

std::string readTextFile(const std::string& path, const char* what) {
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw InputError(path + ": cannot read " + what + ": is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open " + what + ": " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// ---- YAML ------------------------------------------------------------------------------------

// "file:line" for a node (yaml-cpp counts lines from 0).
std::string where(const std::string& path, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  return m.line >= 0 ? path + ":" + std::to_string(m.line + 1) : path;
}

std::string scalarText(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

YAML::Node requireKey(const std::string& path, const YAML::Node& doc, const char* key,
                      const char* expected) {
  const YAML::Node n = doc[key];
  if (!n.IsDefined() || n.IsNull()) {
    throw InputError(path + ": missing key '" + key + "' (expected " + expected + ")");
  }
  return n;
}

double toNumber(const std::string& path, const YAML::Node& n, const std::string& key,
                const char* expected) {
  double v = 0.0;
  bool ok = n.IsScalar();
  if (ok) {
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  if (!ok) {
    throw InputError(where(path, n) + ": '" + key + "': expected " + expected + ", got " +
                     scalarText(n));
  }
  if (!std::isfinite(v)) {
    throw InputError(where(path, n) + ": '" + key + "': expected " + expected +
                     ", got a non-finite value " + scalarText(n));
  }
  return v;
}

double thresholdKey(const std::string& path, const YAML::Node& doc, const char* key) {
  const YAML::Node n = requireKey(path, doc, key, "a number in [0, 1]");
  const double v = toNumber(path, n, key, "a number in [0, 1]");
  if (v < 0.0 || v > 1.0) {
    throw InputError(where(path, n) + ": '" + key + "': " + formatNumber(v) + " is outside [0, 1]");
  }
  return v;
}

// ---- Pixel interpretation ---------------------------------------------------------------------

struct Interpretation {
  MapMode mode = MapMode::Trinary;
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
};

// One pixel as nav2's map_io reads it. Gray counts as R = G = B. 'shade' is the mean of the
// colour channels (in trinary mode alpha joins the mean as a fourth channel, as nav2 does);
// occ = 1 - shade (shade when negated). The numerators stay integers so that one division
// gives the exact correctly rounded ratio.
CellState classifyPixel(const std::uint16_t* px, int channels, std::uint32_t maxval,
                        const Interpretation& p) {
  const bool alpha = channels == 2 || channels == 4;
  const std::uint64_t rgb =
      channels <= 2 ? 3ull * px[0] : static_cast<std::uint64_t>(px[0]) + px[1] + px[2];
  const std::uint64_t a = alpha ? px[channels - 1] : maxval;
  const auto threshold = [&](std::uint64_t sum, std::uint64_t full) {
    const double occ = static_cast<double>(p.negate ? sum : full - sum) / static_cast<double>(full);
    if (p.occupied_thresh < occ) return CellState::Occupied;
    if (occ < p.free_thresh) return CellState::Free;
    return CellState::Unknown;
  };
  switch (p.mode) {
    case MapMode::Trinary:
      return alpha ? threshold(rgb + a, 4ull * maxval) : threshold(rgb, 3ull * maxval);
    case MapMode::Scale:
      // nav2: any pixel not fully opaque is unknown; values between the thresholds are
      // graded occupancy in nav2, and Unknown in our tri-state.
      if (alpha && a != maxval) return CellState::Unknown;
      return threshold(rgb, 3ull * maxval);
    case MapMode::Raw: {
      // nav2: the pixel value itself is the occupancy percentage, > 100 unknown. We read
      // percentages as nav2's map_saver does: <= free_thresh*100 free, >= occupied_thresh*100
      // occupied (both rounded to integers), between unknown.
      const double value = std::round(static_cast<double>(rgb) * 255.0 / (3.0 * maxval));
      if (value > 100.0) return CellState::Unknown;
      if (value <= std::rint(p.free_thresh * 100.0)) return CellState::Free;
      if (value >= std::rint(p.occupied_thresh * 100.0)) return CellState::Occupied;
      return CellState::Unknown;
    }
  }
  return CellState::Unknown;
}

// Image row 0 is the top; grid row 0 is the bottom. This is the one place rows flip.
Grid<CellState> interpretImage(const RasterImage& img, const GridGeometry& g,
                               const Interpretation& p) {
  Grid<CellState> cells(g, CellState::Unknown);
  const std::size_t per_row = static_cast<std::size_t>(img.width) * img.channels;
  // A gray image without alpha has at most 65536 shades: classify each once.
  std::vector<CellState> lut;
  if (img.channels == 1) {
    lut.resize(static_cast<std::size_t>(img.maxval) + 1);
    for (std::uint32_t v = 0; v <= img.maxval; ++v) {
      const auto s = static_cast<std::uint16_t>(v);
      lut[v] = classifyPixel(&s, 1, img.maxval, p);
    }
  }
  for (int y = 0; y < img.height; ++y) {
    const std::uint16_t* row = img.samples.data() + static_cast<std::size_t>(y) * per_row;
    CellState* out = &cells[static_cast<std::size_t>(img.height - 1 - y) * img.width];
    for (int x = 0; x < img.width; ++x) {
      const std::uint16_t* px = row + static_cast<std::size_t>(x) * img.channels;
      out[x] = img.channels == 1 ? lut[*px] : classifyPixel(px, img.channels, img.maxval, p);
    }
  }
  return cells;
}

RawMap rawFromImage(const RasterImage& img, double resolution, double ox, double oy, double yaw,
                    const Interpretation& p) {
  RawMap m;
  m.geometry.resolution = resolution;
  m.geometry.origin_x = ox;
  m.geometry.origin_y = oy;
  m.geometry.width = img.width;
  m.geometry.height = img.height;
  m.origin_yaw = yaw;
  m.cells = interpretImage(img, m.geometry, p);
  return m;
}

void checkCellLimit(const std::string& what, std::size_t cells, std::size_t max_cells) {
  if (cells > max_cells) {
    throw InputError(what + " has " + std::to_string(cells) + " cells, above the cell limit of " +
                     std::to_string(max_cells) + " (max_cells)");
  }
}

// ---- HouseExpo -------------------------------------------------------------------------------

Vec2 jsonPoint(const std::string& path, const nlohmann::json& p, const std::string& field) {
  if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
    throw InputError(path + ": '" + field + "': expected a point [x, y] of two numbers (metres)");
  }
  return {p[0].get<double>(), p[1].get<double>()};
}

}  // namespace

MapMode parseMapMode(const std::string& name) {
  if (name == "trinary") return MapMode::Trinary;
  if (name == "scale") return MapMode::Scale;
  if (name == "raw") return MapMode::Raw;
  throw InputError("unknown map mode '" + name + "': expected trinary, scale or raw");
}

std::string mapModeName(MapMode mode) {
  switch (mode) {
    case MapMode::Trinary:
      return "trinary";
    case MapMode::Scale:
      return "scale";
    case MapMode::Raw:
      return "raw";
  }
  return "trinary";
}

RosMapYaml readRosMapYaml(const std::string& yaml_path) {
  const std::string text = readTextFile(yaml_path, "map YAML");
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(yaml_path + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": YAML parse error: " + e.msg);
  }
  if (!doc.IsMap()) {
    throw InputError(yaml_path +
                     ": expected a YAML mapping with the map_server keys image, resolution, "
                     "origin, negate, occupied_thresh, free_thresh (and optionally mode)");
  }
  RosMapYaml y;
  {
    const YAML::Node n = requireKey(yaml_path, doc, "image", "an image file name");
    if (!n.IsScalar() || n.Scalar().empty()) {
      throw InputError(where(yaml_path, n) +
                       ": 'image': expected a non-empty image file name, got " + scalarText(n));
    }
    const fs::path image(n.Scalar());
    y.image =
        image.is_absolute() ? image.string() : (fs::path(yaml_path).parent_path() / image).string();
  }
  {
    const YAML::Node n =
        requireKey(yaml_path, doc, "resolution", "a number > 0 (metres per pixel)");
    y.resolution = toNumber(yaml_path, n, "resolution", "a number > 0 (metres per pixel)");
    if (!(y.resolution > 0)) {
      throw InputError(where(yaml_path, n) +
                       ": 'resolution': expected a number > 0 (metres per pixel), got " +
                       formatNumber(y.resolution));
    }
  }
  {
    const char* expected = "a list [x, y, yaw] of 3 numbers (metres, metres, radians)";
    const YAML::Node n = requireKey(yaml_path, doc, "origin", expected);
    if (!n.IsSequence() || n.size() != 3) {
      throw InputError(where(yaml_path, n) + ": 'origin': expected " + expected + ", got " +
                       (n.IsSequence() ? std::to_string(n.size()) + " elements" : scalarText(n)));
    }
    y.origin_x = toNumber(yaml_path, n[0], "origin[0]", "a number (metres)");
    y.origin_y = toNumber(yaml_path, n[1], "origin[1]", "a number (metres)");
    y.origin_yaw = toNumber(yaml_path, n[2], "origin[2]", "a number (radians)");
  }
  {
    const YAML::Node n = requireKey(yaml_path, doc, "negate", "0, 1, true or false");
    const std::string t = n.IsScalar() ? n.Scalar() : std::string();
    if (t == "0" || t == "false" || t == "False" || t == "FALSE") {
      y.negate = false;
    } else if (t == "1" || t == "true" || t == "True" || t == "TRUE") {
      y.negate = true;
    } else {
      throw InputError(where(yaml_path, n) + ": 'negate': expected 0, 1, true or false, got " +
                       scalarText(n));
    }
  }
  y.occupied_thresh = thresholdKey(yaml_path, doc, "occupied_thresh");
  y.free_thresh = thresholdKey(yaml_path, doc, "free_thresh");
  if (!(y.free_thresh < y.occupied_thresh)) {
    throw InputError(where(yaml_path, doc["free_thresh"]) + ": 'free_thresh' " +
                     formatNumber(y.free_thresh) + " must be below 'occupied_thresh' " +
                     formatNumber(y.occupied_thresh));
  }
  const YAML::Node mode = doc["mode"];
  if (mode.IsDefined() && !mode.IsNull()) {
    if (!mode.IsScalar()) {
      throw InputError(where(yaml_path, mode) + ": 'mode': expected trinary, scale or raw, got " +
                       scalarText(mode));
    }
    try {
      y.mode = parseMapMode(mode.Scalar());
    } catch (const InputError&) {
      throw InputError(where(yaml_path, mode) + ": 'mode': expected trinary, scale or raw, got " +
                       scalarText(mode));
    }
  }
  return y;
}

RawMap loadRosMap(const std::string& yaml_path) {
  return loadRosMap(yaml_path, kDefaultMaxCells);
}

RawMap loadRosMap(const std::string& yaml_path, std::size_t max_cells) {
  const RosMapYaml y = readRosMapYaml(yaml_path);
  RasterImage img;
  try {
    img = readRasterImage(y.image, max_cells);
  } catch (const InputError& e) {
    throw InputError(yaml_path + ": 'image': " + e.what());
  }
  return rawFromImage(img, y.resolution, y.origin_x, y.origin_y, y.origin_yaw,
                      {y.mode, y.negate, y.occupied_thresh, y.free_thresh});
}

RawMap loadImageMap(const std::string& image_path, double resolution_m) {
  return loadImageMap(image_path, resolution_m, kDefaultMaxCells);
}

RawMap loadImageMap(const std::string& image_path, double resolution_m, std::size_t max_cells) {
  if (!std::isfinite(resolution_m) || !(resolution_m > 0)) {
    throw InputError(image_path +
                     ": a plain image map needs its resolution: expected image_resolution_m "
                     "(--image-resolution) > 0 in metres per pixel, got " +
                     formatNumber(resolution_m));
  }
  const RasterImage img = readRasterImage(image_path, max_cells);
  return rawFromImage(img, resolution_m, 0.0, 0.0, 0.0, Interpretation{});
}

RawMap loadHouseExpo(const std::string& json_path, double resolution_m) {
  return loadHouseExpo(json_path, resolution_m, kDefaultMaxCells);
}

RawMap loadHouseExpo(const std::string& json_path, double resolution_m, std::size_t max_cells) {
  const double res = resolution_m == 0.0 ? 0.01 : resolution_m;
  if (!std::isfinite(res) || !(res > 0)) {
    throw InputError(json_path +
                     ": rasterisation resolution: expected a number > 0 (metres), got " +
                     formatNumber(resolution_m));
  }
  const std::string text = readTextFile(json_path, "HouseExpo JSON");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number too large for a double ("1e3300").
    throw InputError(json_path + ": JSON parse error: " + e.what());
  }
  if (!doc.is_object()) throw InputError(json_path + ": expected a JSON object with 'verts'");
  if (!doc.contains("verts")) {
    throw InputError(json_path +
                     ": missing 'verts' (expected an array of at least 3 [x, y] points in metres)");
  }
  const auto& verts = doc["verts"];
  if (!verts.is_array() || verts.size() < 3) {
    throw InputError(json_path +
                     ": 'verts': expected an array of at least 3 [x, y] points in metres, got " +
                     (verts.is_array() ? std::to_string(verts.size()) + " points"
                                       : std::string(verts.type_name())));
  }
  std::vector<Vec2> poly;
  for (std::size_t i = 0; i < verts.size(); ++i) {
    poly.push_back(jsonPoint(json_path, verts[i], "verts[" + std::to_string(i) + "]"));
  }
  double minx = poly[0].x, maxx = poly[0].x, miny = poly[0].y, maxy = poly[0].y;
  for (const auto& p : poly) {
    minx = std::min(minx, p.x);
    maxx = std::max(maxx, p.x);
    miny = std::min(miny, p.y);
    maxy = std::max(maxy, p.y);
  }
  if (doc.contains("bbox")) {
    const auto& bb = doc["bbox"];
    if (!bb.is_object() || !bb.contains("min") || !bb.contains("max")) {
      throw InputError(json_path + ": 'bbox': expected {\"min\": [x, y], \"max\": [x, y]}");
    }
    const Vec2 lo = jsonPoint(json_path, bb["min"], "bbox.min");
    const Vec2 hi = jsonPoint(json_path, bb["max"], "bbox.max");
    if (!(hi.x > lo.x) || !(hi.y > lo.y)) {
      throw InputError(json_path + ": 'bbox': expected max > min on both axes");
    }
    minx = std::min(minx, lo.x);
    miny = std::min(miny, lo.y);
    maxx = std::max(maxx, hi.x);
    maxy = std::max(maxy, hi.y);
  }
  if (!(maxx > minx) || !(maxy > miny)) {
    throw InputError(json_path + ": 'verts': the polygon has no area");
  }
  // The grid covers the box plus a 5 cm (at least one cell) occupied margin: the outside wall.
  const int pad = std::max(1, static_cast<int>(std::ceil(0.05 / res - 1e-9)));
  const double wcells = std::ceil((maxx - minx) / res - 1e-9) + 2.0 * pad;
  const double hcells = std::ceil((maxy - miny) / res - 1e-9) + 2.0 * pad;
  if (wcells * hcells > static_cast<double>(max_cells) ||
      wcells > std::numeric_limits<int>::max() || hcells > std::numeric_limits<int>::max()) {
    throw InputError(
        json_path + ": a " + formatNumber(maxx - minx) + " x " + formatNumber(maxy - miny) +
        " m HouseExpo map at " + formatNumber(res) + " m needs " + formatNumber(wcells * hcells) +
        " cells, above the cell limit of " + std::to_string(max_cells) + " (max_cells)");
  }
  RawMap m;
  m.geometry.resolution = res;
  m.geometry.origin_x = minx - pad * res;
  m.geometry.origin_y = miny - pad * res;
  m.geometry.width = static_cast<int>(wcells);
  m.geometry.height = static_cast<int>(hcells);
  m.cells = Grid<CellState>(m.geometry, CellState::Occupied);
  // Scanline fill, even-odd rule: a cell is free when its centre is inside the polygon.
  std::vector<double> xs;
  const std::size_t n = poly.size();
  for (int j = 0; j < m.geometry.height; ++j) {
    const double yc = m.geometry.origin_y + (j + 0.5) * res;
    xs.clear();
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 a = poly[k], b = poly[(k + 1) % n];
      if ((a.y > yc) != (b.y > yc)) xs.push_back(a.x + (yc - a.y) * (b.x - a.x) / (b.y - a.y));
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      const int i0 =
          std::max(0, static_cast<int>(std::ceil((xs[k] - m.geometry.origin_x) / res - 0.5)));
      const int i1 =
          std::min(m.geometry.width,
                   static_cast<int>(std::ceil((xs[k + 1] - m.geometry.origin_x) / res - 0.5)));
      for (int i = i0; i < i1; ++i) m.cells.at({i, j}) = CellState::Free;
    }
  }
  return m;
}

void saveRosMap(const std::string& prefix, const RawMap& map) {
  const GridGeometry& g = map.geometry;
  if (g.width <= 0 || g.height <= 0 || map.cells.size() != g.size()) {
    throw InputError(prefix +
                     ": cannot save an empty map or one whose cells do not match its size");
  }
  const std::string pgm_path = prefix + ".pgm";
  const std::string yaml_path = prefix + ".yaml";
  std::vector<std::uint8_t> pixels(g.size());
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const CellState s = map.cells.at({x, y});
      pixels[static_cast<std::size_t>(g.height - 1 - y) * g.width + x] = s == CellState::Free ? 254
                                                                         : s == CellState::Occupied
                                                                             ? 0
                                                                             : 205;
    }
  }
  writePgm(pgm_path, g.width, g.height, pixels);
  std::string image = fs::path(pgm_path).filename().string();
  std::string quoted = "\"";
  for (const char c : image) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  quoted += '"';
  // 254 reads as occ 1/255 < 0.196 (free), 205 as 50/255 = 0.19608 (unknown), 0 as 1
  // (occupied): the nav2 defaults, so a save followed by a load gives back every cell.
  std::ostringstream y;
  y << "image: " << quoted << "\n"
    << "mode: trinary\n"
    << "resolution: " << formatNumber(g.resolution) << "\n"
    << "origin: [" << formatNumber(g.origin_x) << ", " << formatNumber(g.origin_y) << ", "
    << formatNumber(map.origin_yaw) << "]\n"
    << "negate: 0\n"
    << "occupied_thresh: 0.65\n"
    << "free_thresh: 0.196\n";
  const std::string tmp = yaml_path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(yaml_path + ": cannot open for writing: " + std::strerror(errno));
    out << y.str();
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw InputError(yaml_path + ": write failed");
    }
  }
  std::error_code ec;
  fs::rename(tmp, yaml_path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw InputError(yaml_path + ": cannot rename the temporary file: " + ec.message());
  }
}

TruthMap toTruth(const RawMap& map, UnknownAs unknown_as) {
  TruthMap t(map.cells.geometry(), CellState::Occupied);
  const CellState unknown = unknown_as == UnknownAs::Free ? CellState::Free : CellState::Occupied;
  for (std::size_t i = 0; i < map.cells.size(); ++i) {
    const CellState s = map.cells[i];
    t[i] = s == CellState::Unknown ? unknown : s;
  }
  return t;
}

GridGeometry resampledGeometry(const GridGeometry& geometry, double resolution_m) {
  if (!std::isfinite(resolution_m) || !(resolution_m > 0)) {
    throw InputError("resolution_m: expected a number > 0 (metres), got " +
                     formatNumber(resolution_m));
  }
  const double ratio = geometry.resolution / resolution_m;
  const double w = std::max(1.0, std::ceil(geometry.width * ratio - 1e-9));
  const double h = std::max(1.0, std::ceil(geometry.height * ratio - 1e-9));
  if (w > std::numeric_limits<int>::max() || h > std::numeric_limits<int>::max() ||
      w * h > 9.0e18) {
    throw InputError("resolution_m " + formatNumber(resolution_m) + " makes a " + formatNumber(w) +
                     " x " + formatNumber(h) + " grid, too large");
  }
  GridGeometry g = geometry;
  g.resolution = resolution_m;
  g.width = static_cast<int>(w);
  g.height = static_cast<int>(h);
  return g;
}

TruthMap resample(const TruthMap& truth, double resolution_m) {
  const GridGeometry& src = truth.geometry();
  const GridGeometry dst = resampledGeometry(src, resolution_m);
  if (dst == src) return truth;
  // Source cells overlapping destination cell i along one axis: [lo[i], hi[i]); a range
  // reaching past the source (lo >= n or hi > n) makes the cell occupied.
  const double step = resolution_m / src.resolution;
  const auto ranges = [&](int n_dst, std::vector<int>& lo, std::vector<int>& hi) {
    lo.resize(n_dst);
    hi.resize(n_dst);
    for (int i = 0; i < n_dst; ++i) {
      lo[i] = static_cast<int>(std::floor(i * step + 1e-9));
      hi[i] = std::max(lo[i] + 1, static_cast<int>(std::ceil((i + 1) * step - 1e-9)));
    }
  };
  std::vector<int> xlo, xhi, ylo, yhi;
  ranges(dst.width, xlo, xhi);
  ranges(dst.height, ylo, yhi);
  TruthMap out(dst, CellState::Occupied);
  for (int y = 0; y < dst.height; ++y) {
    if (yhi[y] > src.height) continue;
    for (int x = 0; x < dst.width; ++x) {
      if (xhi[x] > src.width) continue;
      bool occupied = false;
      for (int sy = ylo[y]; sy < yhi[y] && !occupied; ++sy) {
        for (int sx = xlo[x]; sx < xhi[x]; ++sx) {
          if (truth.at({sx, sy}) != CellState::Free) {
            occupied = true;
            break;
          }
        }
      }
      out.at({x, y}) = occupied ? CellState::Occupied : CellState::Free;
    }
  }
  return out;
}

namespace {

// A generated map at the requested resolution: drawn at it directly, or, coarser than its
// generator draws (0.1 m indoors), drawn at its default and resampled like any map.
TruthMap generateAt(MapKind kind, std::uint64_t seed, const MapLoadOptions& options,
                    const std::string& name) {
  const bool coarser = options.resolution_m > coarsestResolution(kind);
  const double draw = coarser ? 0.0 : options.resolution_m;
  const GridGeometry g = generatedGeometry(kind, draw);
  checkCellLimit("map '" + name + "' at " + formatNumber(g.resolution) + " m", g.size(),
                 options.max_cells);
  if (!coarser) return generateMap(kind, seed, draw);
  const GridGeometry r = resampledGeometry(g, options.resolution_m);
  checkCellLimit("map '" + name + "' at " + formatNumber(r.resolution) + " m", r.size(),
                 options.max_cells);
  return resample(generateMap(kind, seed, draw), options.resolution_m);
}

}  // namespace

LoadedMap loadMap(const std::string& name_or_path, const MapLoadOptions& options) {
  if (!std::isfinite(options.resolution_m) || options.resolution_m < 0) {
    throw InputError("resolution_m: expected 0 (the map's own) or a number > 0 (metres), got " +
                     formatNumber(options.resolution_m));
  }
  if (!std::isfinite(options.image_resolution_m) || options.image_resolution_m < 0) {
    throw InputError("image_resolution_m: expected a number > 0 (metres per pixel), got " +
                     formatNumber(options.image_resolution_m));
  }
  if (options.max_cells == 0) throw InputError("max_cells: expected a number > 0");
  LoadedMap out;
  RawMap raw;
  if (const auto generated = parseGeneratedMapName(name_or_path)) {
    // "KIND@SEED": a map of a generated family, drawn like the bundled ones.
    out.name = name_or_path;
    out.kind = mapKindName(generated->kind);
    out.source = "generated: " + out.kind + " seed " + std::to_string(generated->seed);
    out.truth = generateAt(generated->kind, generated->seed, options, out.name);
    return out;
  }
  if (const auto bundled = findBundledMap(name_or_path)) {
    out.name = bundled->name;
    out.kind = bundled->kind;
    out.source = bundled->source;
    if (bundled->kind != "ros") {
      const MapKind kind = parseMapKind(bundled->kind);
      // A generated map is drawn at the requested resolution directly, not resampled.
      out.truth = generateAt(kind, kBundledMapSeed, options, out.name);
      return out;
    }
    raw = loadRosMap(bundled->source, options.max_cells);
  } else {
    const std::string ext = lowerExtension(name_or_path);
    out.name = fs::path(name_or_path).stem().string();
    out.source = name_or_path;
    if (ext == ".yaml" || ext == ".yml") {
      out.kind = "ros";
      raw = loadRosMap(name_or_path, options.max_cells);
    } else if (ext == ".png" || ext == ".pgm") {
      out.kind = "image";
      if (options.image_resolution_m == 0.0) {
        std::error_code ec;
        if (!fs::exists(name_or_path, ec)) {
          throw InputError(name_or_path + ": cannot open image file: no such file");
        }
        throw InputError(name_or_path +
                         ": a plain image map needs its resolution: expected image_resolution_m "
                         "(--image-resolution R) in metres per pixel");
      }
      raw = loadImageMap(name_or_path, options.image_resolution_m, options.max_cells);
    } else if (ext == ".json") {
      out.kind = "houseexpo";
      raw = loadHouseExpo(name_or_path, options.image_resolution_m, options.max_cells);
    } else {
      std::string names;
      for (const auto& m : bundledMaps()) names += (names.empty() ? "" : ", ") + m.name;
      throw InputError(name_or_path +
                       ": not a bundled map and not a map file: expected a .yaml/.yml (ROS "
                       "map_server), .png/.pgm (plain image) or .json (HouseExpo) file, or one "
                       "of the bundled maps: " +
                       names);
    }
  }
  out.truth = toTruth(raw, options.unknown_as);
  if (options.resolution_m > 0) {
    const GridGeometry g = resampledGeometry(out.truth.geometry(), options.resolution_m);
    checkCellLimit(name_or_path + " at " + formatNumber(options.resolution_m) + " m", g.size(),
                   options.max_cells);
    out.truth = resample(out.truth, options.resolution_m);
  }
  return out;
}

}  // namespace exsim
