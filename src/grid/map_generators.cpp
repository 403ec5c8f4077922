#include "grid/map_generators.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "grid/error.h"
#include "grid/format_number.h"
#include "grid/free_region.h"
#include "grid/map_io.h"

namespace exsim {

namespace {

// ---- Deterministic randomness ------------------------------------------------------------

// splitmix64: every value below comes from integer arithmetic on its raw output, so a seed
// gives the same map with every compiler and standard library.
class MapRng {
 public:
  explicit MapRng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform integer in [lo, hi] (modulo bias below 2^-40 for our ranges).
  int range(int lo, int hi) {
    if (hi <= lo) return lo;
    const auto span = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo + 1);
    return static_cast<int>(lo + static_cast<std::int64_t>(next() % span));
  }
  /// True with probability percent / 100.
  bool chance(int percent) { return range(0, 99) < percent; }

 private:
  std::uint64_t state_;
};

// ---- Layout in centimetres -----------------------------------------------------------------

// An axis-aligned box in whole centimetres, half-open: [x0, x1) x [y0, y1).
struct Box {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int w() const { return x1 - x0; }
  int h() const { return y1 - y0; }
  long long area() const { return static_cast<long long>(w()) * h(); }
};

bool overlaps(int a0, int a1, int b0, int b1) {
  return a0 < b1 && b0 < a1;
}
bool overlaps(const Box& a, const Box& b) {
  return overlaps(a.x0, a.x1, b.x0, b.x1) && overlaps(a.y0, a.y1, b.y0, b.y1);
}
// The larger of the axis gaps between two boxes: a lower bound of their Euclidean distance.
int gap(const Box& a, const Box& b) {
  const int gx = std::max(a.x0 - b.x1, b.x0 - a.x1);
  const int gy = std::max(a.y0 - b.y1, b.y0 - a.y1);
  return std::max(gx, gy);
}

enum class ShapeType { Rect, Disc };
// A filled shape: a box, or a disc of radius r centred at (cx, cy).
struct Shape {
  ShapeType type = ShapeType::Rect;
  Box box;
  int cx = 0, cy = 0, r = 0;
};

// An opening through a wall: 'box' spans the wall's thickness; 'in_vertical_wall' when the
// wall runs along y (the box's x extent is the wall thickness).
struct Door {
  Box box;
  bool in_vertical_wall = false;
};

// Draws centimetre shapes onto a grid: a cell takes the state of the shape holding its centre.
class Canvas {
 public:
  Canvas(const GridGeometry& g, CellState fill)
      : cm_per_cell_(g.resolution * 100.0), map_(g, fill) {}

  void rect(const Box& b, CellState s) {
    const auto [x0, x1] = span(b.x0, b.x1, map_.width(), s == CellState::Occupied);
    const auto [y0, y1] = span(b.y0, b.y1, map_.height(), s == CellState::Occupied);
    for (int y = y0; y < y1; ++y) {
      auto* row = &map_[static_cast<std::size_t>(y) * map_.width()];
      std::fill(row + x0, row + x1, s);
    }
  }
  void disc(int cx, int cy, int r, CellState s) {
    const auto [x0, x1] = span(cx - r, cx + r, map_.width(), s == CellState::Occupied);
    const auto [y0, y1] = span(cy - r, cy + r, map_.height(), s == CellState::Occupied);
    const double r2 = static_cast<double>(r) * r;
    for (int y = y0; y < y1; ++y) {
      const double dy = (y + 0.5) * cm_per_cell_ - cy;
      for (int x = x0; x < x1; ++x) {
        const double dx = (x + 0.5) * cm_per_cell_ - cx;
        if (dx * dx + dy * dy <= r2) map_.at({x, y}) = s;
      }
    }
  }
  void shape(const Shape& sh, CellState s) {
    if (sh.type == ShapeType::Disc) {
      disc(sh.cx, sh.cy, sh.r, s);
    } else {
      rect(sh.box, s);
    }
  }
  TruthMap& map() { return map_; }

 private:
  // Cells whose centres lie in [a, b) cm. A thin occupied shape keeps at least the cell
  // holding its middle, so walls never vanish at coarse resolutions.
  std::pair<int, int> span(int a, int b, int n, bool keep_one) const {
    int lo = static_cast<int>(std::ceil(a / cm_per_cell_ - 0.5));
    int hi = static_cast<int>(std::ceil(b / cm_per_cell_ - 0.5));
    if (lo >= hi && keep_one && a < b) {
      lo = static_cast<int>(std::floor(0.5 * (a + b) / cm_per_cell_));
      hi = lo + 1;
    }
    return {std::clamp(lo, 0, n), std::clamp(hi, 0, n)};
  }

  double cm_per_cell_;
  TruthMap map_;
};

struct KindSpec {
  MapKind kind;
  const char* name;
  int width_cm, height_cm;
  double default_res, coarsest_res;
};

constexpr std::array<KindSpec, 5> kSpecs = {{
    {MapKind::Simple, "simple", 1000, 800, 0.01, 0.1},
    {MapKind::OfficeEmpty, "office-empty", 2500, 1500, 0.01, 0.1},
    {MapKind::OfficeCluttered, "office-cluttered", 2500, 1500, 0.01, 0.1},
    {MapKind::CampusRoads, "campus-roads", 15000, 10000, 0.05, 0.5},
    {MapKind::CampusBuildings, "campus-buildings", 15000, 10000, 0.05, 0.5},
}};

const KindSpec& spec(MapKind kind) {
  for (const auto& s : kSpecs) {
    if (s.kind == kind) return s;
  }
  throw std::invalid_argument("unknown MapKind");
}

constexpr int kDoorMin = 90, kDoorMax = 120;  // doorway widths, cm

// ---- simple: a few rooms by binary space partition -----------------------------------------

struct RoomsLayout {
  std::vector<Box> rooms;
  std::vector<Door> doors;
};

// Splits 'interior' into 'target' rooms (fewer if they would get too small), each split wall
// getting one doorway, so the rooms form a connected tree. A new wall never ends in front of
// an existing doorway.
RoomsLayout partitionRooms(MapRng& rng, const Box& interior, int target, int min_room, int wall) {
  constexpr int kDoorClear = 45;  // cm between a doorway and a wall abutting its wall
  RoomsLayout out;
  out.rooms.push_back(interior);
  std::vector<bool> final_leaf(1, false);
  while (static_cast<int>(out.rooms.size()) < target) {
    int pick = -1;
    for (int i = 0; i < static_cast<int>(out.rooms.size()); ++i) {
      if (final_leaf[i]) continue;
      if (pick < 0 || out.rooms[i].area() > out.rooms[pick].area()) pick = i;
    }
    if (pick < 0) break;
    const Box r = out.rooms[pick];
    const bool vertical = r.w() > r.h() + 100 || (r.w() + 100 >= r.h() && rng.chance(50));
    const int lo = (vertical ? r.x0 : r.y0) + min_room;
    const int hi = (vertical ? r.x1 : r.y1) - min_room - wall;
    const int length = vertical ? r.h() : r.w();
    bool done = false;
    for (int attempt = 0; attempt < 20 && hi >= lo && length >= kDoorMax + 60; ++attempt) {
      const int s = rng.range(lo, hi);
      bool clash = false;
      for (const auto& d : out.doors) {
        if (vertical && !d.in_vertical_wall && (d.box.y1 == r.y0 || d.box.y0 == r.y1) &&
            overlaps(d.box.x0 - kDoorClear, d.box.x1 + kDoorClear, s, s + wall)) {
          clash = true;
        }
        if (!vertical && d.in_vertical_wall && (d.box.x1 == r.x0 || d.box.x0 == r.x1) &&
            overlaps(d.box.y0 - kDoorClear, d.box.y1 + kDoorClear, s, s + wall)) {
          clash = true;
        }
      }
      if (clash) continue;
      const int dw = rng.range(kDoorMin, kDoorMax);
      Box a = r, b = r;
      Door door;
      door.in_vertical_wall = vertical;
      if (vertical) {
        a.x1 = s;
        b.x0 = s + wall;
        const int d0 = rng.range(r.y0 + 30, r.y1 - 30 - dw);
        door.box = {s, d0, s + wall, d0 + dw};
      } else {
        a.y1 = s;
        b.y0 = s + wall;
        const int d0 = rng.range(r.x0 + 30, r.x1 - 30 - dw);
        door.box = {d0, s, d0 + dw, s + wall};
      }
      out.rooms[pick] = a;
      out.rooms.push_back(b);
      final_leaf.push_back(false);
      out.doors.push_back(door);
      done = true;
      break;
    }
    if (!done) final_leaf[pick] = true;
  }
  return out;
}

void generateSimple(MapRng& rng, Canvas& c, const KindSpec& k) {
  constexpr int kOuter = 15, kWall = 10;
  const Box interior{kOuter, kOuter, k.width_cm - kOuter, k.height_cm - kOuter};
  const auto layout = partitionRooms(rng, interior, rng.range(3, 5), 250, kWall);
  for (const auto& r : layout.rooms) c.rect(r, CellState::Free);
  for (const auto& d : layout.doors) c.rect(d.box, CellState::Free);
}

// ---- offices: rooms off corridors ------------------------------------------------------------

struct OfficeLayout {
  std::vector<Box> corridors;
  std::vector<Box> rooms;
  std::vector<Door> doors;
};

OfficeLayout layoutOffice(MapRng& rng, const KindSpec& k) {
  constexpr int kOuter = 20, kCorridorWall = 15, kPartition = 10;
  constexpr int kRoomMin = 300, kRoomMax = 550, kRoomLeast = 250;
  const int W = k.width_cm, H = k.height_cm;
  OfficeLayout out;
  const int cw = rng.range(160, 220);
  const int cy0 = rng.range(600, 900) - cw / 2;
  const int cy1 = cy0 + cw;
  out.corridors.push_back({kOuter, cy0, W - kOuter, cy1});
  const bool cross = rng.chance(70);
  int vx0 = 0, vx1 = 0;
  if (cross) {
    const int vw = rng.range(150, 200);
    vx0 = rng.range(900, 1600) - vw / 2;
    vx1 = vx0 + vw;
    out.corridors.push_back({vx0, kOuter, vx1, H - kOuter});
  }
  // Blocks between the corridors and the outer wall; 'below' blocks have the corridor on top.
  struct Block {
    Box box;
    bool below;
  };
  std::vector<Block> blocks;
  for (const bool below : {true, false}) {
    const int y0 = below ? kOuter : cy1 + kCorridorWall;
    const int y1 = below ? cy0 - kCorridorWall : H - kOuter;
    if (cross) {
      blocks.push_back({{kOuter, y0, vx0 - kCorridorWall, y1}, below});
      blocks.push_back({{vx1 + kCorridorWall, y0, W - kOuter, y1}, below});
    } else {
      blocks.push_back({{kOuter, y0, W - kOuter, y1}, below});
    }
  }
  const auto addDoorAcross = [&](int a0, int a1, int c0, int c1, bool in_vertical_wall) {
    // A doorway somewhere along [a0, a1) through the wall spanning [c0, c1).
    const int dw = rng.range(kDoorMin, kDoorMax);
    if (a1 - a0 < dw) return;
    const int d = rng.range(a0, a1 - dw);
    Door door;
    door.in_vertical_wall = in_vertical_wall;
    door.box = in_vertical_wall ? Box{c0, d, c1, d + dw} : Box{d, c0, d + dw, c1};
    out.doors.push_back(door);
  };
  for (const auto& blk : blocks) {
    const Box& b = blk.box;
    std::vector<Box> front;  // the rooms touching the corridor, left to right
    int x = b.x0;
    while (x < b.x1) {
      int width = rng.range(kRoomMin, kRoomMax);
      if (b.x1 - (x + width + kPartition) < kRoomLeast) width = b.x1 - x;
      Box room{x, b.y0, x + width, b.y1};
      x += width + kPartition;
      Box fr = room;
      if (room.h() >= 560 && rng.chance(50)) {
        // A back room behind the front room, reached through it.
        const int depth = rng.range(260, room.h() - 260 - kPartition);
        Box back = room;
        if (blk.below) {
          fr.y0 = room.y1 - depth;
          back.y1 = fr.y0 - kPartition;
          addDoorAcross(room.x0 + 30, room.x1 - 30, back.y1, fr.y0, false);
        } else {
          fr.y1 = room.y0 + depth;
          back.y0 = fr.y1 + kPartition;
          addDoorAcross(room.x0 + 30, room.x1 - 30, fr.y1, back.y0, false);
        }
        out.rooms.push_back(back);
        if (cross && rng.chance(50)) {
          if (back.x1 == vx0 - kCorridorWall)
            addDoorAcross(back.y0 + 30, back.y1 - 30, back.x1, vx0, true);
          if (back.x0 == vx1 + kCorridorWall)
            addDoorAcross(back.y0 + 30, back.y1 - 30, vx1, back.x0, true);
        }
      }
      out.rooms.push_back(fr);
      front.push_back(fr);
      // Every front room opens onto the main corridor.
      if (blk.below) {
        addDoorAcross(fr.x0 + 30, fr.x1 - 30, fr.y1, cy0, false);
      } else {
        addDoorAcross(fr.x0 + 30, fr.x1 - 30, cy1, fr.y0, false);
      }
      if (cross && rng.chance(50)) {
        if (fr.x1 == vx0 - kCorridorWall) addDoorAcross(fr.y0 + 30, fr.y1 - 30, fr.x1, vx0, true);
        if (fr.x0 == vx1 + kCorridorWall) addDoorAcross(fr.y0 + 30, fr.y1 - 30, vx1, fr.x0, true);
      }
    }
    // Some neighbouring front rooms share a door, which makes loops.
    for (std::size_t i = 0; i + 1 < front.size(); ++i) {
      if (!rng.chance(30)) continue;
      const int y0 = std::max(front[i].y0, front[i + 1].y0) + 40;
      const int y1 = std::min(front[i].y1, front[i + 1].y1) - 40;
      addDoorAcross(y0, y1, front[i].x1, front[i + 1].x0, true);
    }
  }
  return out;
}

// Furniture: rectangles (desks, shelves), discs (tables, pillars) and L shapes. Their bounding
// boxes keep kGap from each other and from the room's walls, except that a rectangle may stand
// flush against one wall (never in a corner), and none enters the zone in front of a doorway.
// Inflated by the robot radius they stay disjoint and touch the walls in at most one stretch,
// so the free space for the robot stays one region and no doorway or corridor closes.
void furnishRoom(MapRng& rng, const Box& room, const std::vector<Box>& keep_out,
                 std::vector<Shape>& shapes) {
  constexpr int kGap = 90;
  std::vector<Box> placed;
  const long long area_m2 = room.area() / 10000;
  const int target = static_cast<int>(std::max<long long>(1, area_m2 / 5));
  for (int attempt = 0; attempt < 40 * target && static_cast<int>(placed.size()) < target;
       ++attempt) {
    const int type = rng.range(0, 9);  // 0-3 desk, 4-5 shelf, 6-7 disc, 8-9 L
    int w = 0, h = 0;
    bool flush = false;
    if (type <= 3) {
      w = rng.range(60, 160);
      h = rng.range(60, 90);
      flush = rng.chance(50);
    } else if (type <= 5) {
      w = rng.range(80, 200);
      h = rng.range(30, 50);
      flush = rng.chance(90);
    } else if (type <= 7) {
      w = h = 2 * rng.range(20, 50);
    } else {
      w = rng.range(100, 180);
      h = rng.range(100, 180);
    }
    if (rng.chance(50)) std::swap(w, h);
    Box b;
    if (flush) {
      const int side = rng.range(0, 3);  // 0 bottom, 1 top, 2 left, 3 right
      const bool along_x = side <= 1;
      // The long side lies along the wall, like a desk or a shelf against it.
      if (along_x ? w < h : h < w) std::swap(w, h);
      const int len = along_x ? w : h;
      const int depth = along_x ? h : w;
      // Never in a corner, and the side facing into the room keeps the gap to the far wall.
      if ((along_x ? room.h() : room.w()) - depth < kGap) continue;
      const int a0 = (along_x ? room.x0 : room.y0) + kGap;
      const int a1 = (along_x ? room.x1 : room.y1) - kGap - len;
      if (a1 < a0) continue;
      const int a = rng.range(a0, a1);
      switch (side) {
        case 0:
          b = {a, room.y0, a + w, room.y0 + h};
          break;
        case 1:
          b = {a, room.y1 - h, a + w, room.y1};
          break;
        case 2:
          b = {room.x0, a, room.x0 + w, a + h};
          break;
        default:
          b = {room.x1 - w, a, room.x1, a + h};
          break;
      }
    } else {
      if (room.w() - 2 * kGap < w || room.h() - 2 * kGap < h) continue;
      const int x0 = rng.range(room.x0 + kGap, room.x1 - kGap - w);
      const int y0 = rng.range(room.y0 + kGap, room.y1 - kGap - h);
      b = {x0, y0, x0 + w, y0 + h};
    }
    bool ok = true;
    for (const auto& p : placed) ok = ok && gap(p, b) >= kGap;
    for (const auto& z : keep_out) ok = ok && !overlaps(z, b);
    if (!ok) continue;
    placed.push_back(b);
    if (type <= 5) {
      shapes.push_back({ShapeType::Rect, b, 0, 0, 0});
    } else if (type <= 7) {
      shapes.push_back({ShapeType::Disc, b, b.x0 + w / 2, b.y0 + h / 2, w / 2});
    } else {
      // An L: two arms along two sides of the box, meeting at one of its corners.
      const int t = rng.range(50, 70);
      const int corner = rng.range(0, 3);
      const bool left = corner == 0 || corner == 2, bottom = corner <= 1;
      const Box arm_h = bottom ? Box{b.x0, b.y0, b.x1, b.y0 + t} : Box{b.x0, b.y1 - t, b.x1, b.y1};
      const Box arm_v = left ? Box{b.x0, b.y0, b.x0 + t, b.y1} : Box{b.x1 - t, b.y0, b.x1, b.y1};
      shapes.push_back({ShapeType::Rect, arm_h, 0, 0, 0});
      shapes.push_back({ShapeType::Rect, arm_v, 0, 0, 0});
    }
  }
}

void generateOffice(MapRng& rng, Canvas& c, const KindSpec& k, bool cluttered) {
  const auto layout = layoutOffice(rng, k);
  MapRng furniture_rng(rng.next() ^ 0x8CB92BA72F3D8DD7ull);
  for (const auto& b : layout.corridors) c.rect(b, CellState::Free);
  for (const auto& b : layout.rooms) c.rect(b, CellState::Free);
  for (const auto& d : layout.doors) c.rect(d.box, CellState::Free);
  if (!cluttered) return;
  // The zone on both sides of each doorway stays clear: 120 cm deep, 60 cm wider each way.
  std::vector<Box> keep_out;
  for (const auto& d : layout.doors) {
    const Box& b = d.box;
    keep_out.push_back(d.in_vertical_wall ? Box{b.x0 - 120, b.y0 - 60, b.x1 + 120, b.y1 + 60}
                                          : Box{b.x0 - 60, b.y0 - 120, b.x1 + 60, b.y1 + 120});
  }
  std::vector<Shape> shapes;
  for (const auto& room : layout.rooms) furnishRoom(furniture_rng, room, keep_out, shapes);
  for (const auto& s : shapes) c.shape(s, CellState::Occupied);
}

// ---- campus-roads: a road network between occupied blocks ------------------------------------

// Road centre lines across one axis: a ring road at each end and 'n' jittered inner roads.
struct RoadLines {
  std::vector<int> centre, width;
};

RoadLines roadLines(MapRng& rng, int extent, int border, int n) {
  RoadLines r;
  const int ring = rng.range(500, 800);
  r.centre.push_back(border + ring / 2);
  r.width.push_back(ring);
  const int inner = extent - 2 * border;
  const int step = inner / (n + 1);
  for (int i = 1; i <= n; ++i) {
    r.centre.push_back(border + i * step + rng.range(-step / 4, step / 4));
    r.width.push_back(rng.chance(25) ? rng.range(300, 400) : rng.range(450, 900));
  }
  const int ring2 = rng.range(500, 800);
  r.centre.push_back(extent - border - ring2 / 2);
  r.width.push_back(ring2);
  return r;
}

void generateCampusRoads(MapRng& rng, Canvas& c, const KindSpec& k) {
  constexpr int kBorder = 100;
  const RoadLines vx = roadLines(rng, k.width_cm, kBorder, rng.range(5, 8));
  const RoadLines hy = roadLines(rng, k.height_cm, kBorder, rng.range(3, 5));
  const int nx = static_cast<int>(vx.centre.size()), ny = static_cast<int>(hy.centre.size());
  // Road segments between neighbouring crossings: horizontal ones (i, j)-(i+1, j) first, then
  // vertical ones (i, j)-(i, j+1). Inner segments may be dropped while all crossings stay
  // connected; the ring road is always kept.
  struct Segment {
    int i, j;
    bool horizontal, kept;
  };
  std::vector<Segment> seg;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) seg.push_back({i, j, true, true});
  }
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j + 1 < ny; ++j) seg.push_back({i, j, false, true});
  }
  const auto connected = [&]() {
    std::vector<int> parent(static_cast<std::size_t>(nx * ny));
    std::iota(parent.begin(), parent.end(), 0);
    const auto find = [&](int a) {
      while (parent[a] != a) a = parent[a] = parent[parent[a]];
      return a;
    };
    int groups = nx * ny;
    for (const auto& s : seg) {
      if (!s.kept) continue;
      const int a = find(s.j * nx + s.i);
      const int b = find(s.horizontal ? s.j * nx + s.i + 1 : (s.j + 1) * nx + s.i);
      if (a != b) {
        parent[a] = b;
        --groups;
      }
    }
    return groups == 1;
  };
  for (auto& s : seg) {
    const bool ring = s.horizontal ? (s.j == 0 || s.j == ny - 1) : (s.i == 0 || s.i == nx - 1);
    if (ring || !rng.chance(30)) continue;
    s.kept = false;
    if (!connected()) s.kept = true;
  }
  const auto xLo = [&](int i) { return vx.centre[i] - vx.width[i] / 2; };
  const auto xHi = [&](int i) { return vx.centre[i] - vx.width[i] / 2 + vx.width[i]; };
  const auto yLo = [&](int j) { return hy.centre[j] - hy.width[j] / 2; };
  const auto yHi = [&](int j) { return hy.centre[j] - hy.width[j] / 2 + hy.width[j]; };
  const auto isKept = [&](bool horizontal, int i, int j) {
    for (const auto& s : seg) {
      if (s.horizontal == horizontal && s.i == i && s.j == j) return s.kept;
    }
    return false;
  };
  for (const auto& s : seg) {
    if (!s.kept) continue;
    if (s.horizontal) {
      c.rect({xLo(s.i), yLo(s.j), xHi(s.i + 1), yHi(s.j)}, CellState::Free);
    } else {
      c.rect({xLo(s.i), yLo(s.j), xHi(s.i), yHi(s.j + 1)}, CellState::Free);
    }
  }
  // Squares and parking lots opening onto a road, and footpaths crossing a block between two
  // roads, both attached to kept segments so that they are reachable.
  const int plazas = rng.range(2, 4);
  for (int p = 0; p < plazas; ++p) {
    const int i = rng.range(0, nx - 2), j = rng.range(0, ny - 2);
    const Box blk{xHi(i), yHi(j), xLo(i + 1), yLo(j + 1)};
    const int w = std::min(rng.range(1500, 3000), blk.w() - 400);
    const int h = std::min(rng.range(1000, 2000), blk.h() - 400);
    if (w < 600 || h < 600) continue;
    const int side = rng.range(0, 3);
    const int ax = rng.range(blk.x0 + 200, blk.x1 - 200 - w);
    const int ay = rng.range(blk.y0 + 200, blk.y1 - 200 - h);
    Box b;
    bool ok = false;
    switch (side) {
      case 0:
        b = {ax, blk.y0, ax + w, blk.y0 + h};
        ok = isKept(true, i, j);
        break;
      case 1:
        b = {ax, blk.y1 - h, ax + w, blk.y1};
        ok = isKept(true, i, j + 1);
        break;
      case 2:
        b = {blk.x0, ay, blk.x0 + w, ay + h};
        ok = isKept(false, i, j);
        break;
      default:
        b = {blk.x1 - w, ay, blk.x1, ay + h};
        ok = isKept(false, i + 1, j);
        break;
    }
    if (ok) c.rect(b, CellState::Free);
  }
  const int paths = rng.range(2, 4);
  for (int p = 0; p < paths; ++p) {
    const int i = rng.range(0, nx - 2), j = rng.range(0, ny - 2);
    const Box blk{xHi(i), yHi(j), xLo(i + 1), yLo(j + 1)};
    const int pw = rng.range(250, 350);
    if (rng.chance(50)) {
      if (blk.w() < pw + 600 || !isKept(true, i, j) || !isKept(true, i, j + 1)) continue;
      const int x0 = rng.range(blk.x0 + 300, blk.x1 - 300 - pw);
      c.rect({x0, blk.y0, x0 + pw, blk.y1}, CellState::Free);
    } else {
      if (blk.h() < pw + 600 || !isKept(false, i, j) || !isKept(false, i + 1, j)) continue;
      const int y0 = rng.range(blk.y0 + 300, blk.y1 - 300 - pw);
      c.rect({blk.x0, y0, blk.x1, y0 + pw}, CellState::Free);
    }
  }
}

// ---- campus-buildings: open ground with building footprints --------------------------------

// Buildings (rectangles, L and U footprints) and trees keep their bounding boxes apart and
// away from the border, so the open ground stays one region for the robot.
void generateCampusBuildings(MapRng& rng, Canvas& c, const KindSpec& k) {
  constexpr int kBorder = 100, kBuildingGap = 500, kTreeGap = 150;
  const Box ground{kBorder, kBorder, k.width_cm - kBorder, k.height_cm - kBorder};
  c.rect(ground, CellState::Free);
  std::vector<Box> placed;
  std::vector<Shape> shapes;
  const auto fits = [&](const Box& b, int g) {
    if (b.x0 - ground.x0 < g || ground.x1 - b.x1 < g || b.y0 - ground.y0 < g ||
        ground.y1 - b.y1 < g) {
      return false;
    }
    for (const auto& p : placed) {
      if (gap(p, b) < g) return false;
    }
    return true;
  };
  const int buildings = rng.range(24, 36);
  int count = 0;
  for (int attempt = 0; attempt < 1500 && count < buildings; ++attempt) {
    const int type = rng.range(0, 9);  // 0-4 rectangle, 5-7 L, 8-9 U
    int w = 0, h = 0;
    if (type <= 4) {
      w = rng.range(800, 3000);
      h = rng.range(600, 2000);
    } else if (type <= 7) {
      w = rng.range(1200, 3000);
      h = rng.range(1200, 2500);
    } else {
      w = rng.range(1600, 3200);
      h = rng.range(1200, 2500);
    }
    if (rng.chance(50)) std::swap(w, h);
    const int x0 = rng.range(ground.x0 + kBuildingGap, ground.x1 - kBuildingGap - w);
    const int y0 = rng.range(ground.y0 + kBuildingGap, ground.y1 - kBuildingGap - h);
    const Box b{x0, y0, x0 + w, y0 + h};
    if (ground.x1 - kBuildingGap - w < ground.x0 + kBuildingGap ||
        ground.y1 - kBuildingGap - h < ground.y0 + kBuildingGap || !fits(b, kBuildingGap)) {
      continue;
    }
    placed.push_back(b);
    ++count;
    if (type <= 4) {
      shapes.push_back({ShapeType::Rect, b, 0, 0, 0});
    } else if (type <= 7) {
      const int t = rng.range(500, std::min(1000, std::min(w, h) / 2));
      const int corner = rng.range(0, 3);
      const bool left = corner == 0 || corner == 2, bottom = corner <= 1;
      shapes.push_back({ShapeType::Rect,
                        bottom ? Box{b.x0, b.y0, b.x1, b.y0 + t} : Box{b.x0, b.y1 - t, b.x1, b.y1},
                        0, 0, 0});
      shapes.push_back({ShapeType::Rect,
                        left ? Box{b.x0, b.y0, b.x0 + t, b.y1} : Box{b.x1 - t, b.y0, b.x1, b.y1}, 0,
                        0, 0});
    } else {
      // A U: two wings and a back, the courtyard open on one side (>= 6 m wide).
      const int open = rng.range(0, 3);  // the open side: 0 bottom, 1 top, 2 left, 3 right
      const bool along_x = open <= 1;
      const int span = along_x ? w : h;
      const int t = std::min(rng.range(500, 900), (span - 600) / 2);
      if (along_x) {
        shapes.push_back({ShapeType::Rect, {b.x0, b.y0, b.x0 + t, b.y1}, 0, 0, 0});
        shapes.push_back({ShapeType::Rect, {b.x1 - t, b.y0, b.x1, b.y1}, 0, 0, 0});
        shapes.push_back(
            {ShapeType::Rect,
             open == 0 ? Box{b.x0, b.y1 - t, b.x1, b.y1} : Box{b.x0, b.y0, b.x1, b.y0 + t}, 0, 0,
             0});
      } else {
        shapes.push_back({ShapeType::Rect, {b.x0, b.y0, b.x1, b.y0 + t}, 0, 0, 0});
        shapes.push_back({ShapeType::Rect, {b.x0, b.y1 - t, b.x1, b.y1}, 0, 0, 0});
        shapes.push_back(
            {ShapeType::Rect,
             open == 2 ? Box{b.x1 - t, b.y0, b.x1, b.y1} : Box{b.x0, b.y0, b.x0 + t, b.y1}, 0, 0,
             0});
      }
    }
  }
  const int trees = rng.range(40, 80);
  count = 0;
  for (int attempt = 0; attempt < 600 && count < trees; ++attempt) {
    const int r = rng.range(40, 120);
    const int cx = rng.range(ground.x0 + kTreeGap + r, ground.x1 - kTreeGap - r);
    const int cy = rng.range(ground.y0 + kTreeGap + r, ground.y1 - kTreeGap - r);
    const Box b{cx - r, cy - r, cx + r, cy + r};
    if (!fits(b, kTreeGap)) continue;
    placed.push_back(b);
    shapes.push_back({ShapeType::Disc, b, cx, cy, r});
    ++count;
  }
  for (const auto& s : shapes) c.shape(s, CellState::Occupied);
}

}  // namespace

MapKind parseMapKind(const std::string& name) {
  for (const auto& s : kSpecs) {
    if (name == s.name) return s.kind;
  }
  throw InputError("unknown map kind '" + name +
                   "': expected simple, office-empty, office-cluttered, campus-roads or "
                   "campus-buildings");
}

std::string mapKindName(MapKind kind) {
  return spec(kind).name;
}

std::optional<GeneratedMapName> parseGeneratedMapName(const std::string& name) {
  const auto at = name.rfind('@');
  if (at == std::string::npos || at + 1 >= name.size() || name.size() - at > 20)
    return std::nullopt;
  const std::string kind = name.substr(0, at);
  for (const auto& s : kSpecs) {
    if (kind != s.name) continue;
    std::uint64_t seed = 0;
    for (std::size_t i = at + 1; i < name.size(); ++i) {
      const char c = name[i];
      if (c < '0' || c > '9') return std::nullopt;
      const auto digit = static_cast<std::uint64_t>(c - '0');
      if (seed > (std::numeric_limits<std::uint64_t>::max() - digit) / 10) return std::nullopt;
      seed = seed * 10 + digit;
    }
    return GeneratedMapName{s.kind, seed};
  }
  return std::nullopt;
}

std::string generatedMapName(MapKind kind, std::uint64_t seed) {
  return mapKindName(kind) + "@" + std::to_string(seed);
}

std::vector<MapKind> allMapKinds() {
  std::vector<MapKind> kinds;
  for (const auto& s : kSpecs) kinds.push_back(s.kind);
  return kinds;
}

double defaultResolution(MapKind kind) {
  return spec(kind).default_res;
}

double coarsestResolution(MapKind kind) {
  return spec(kind).coarsest_res;
}

Vec2 generatedSizeM(MapKind kind) {
  const auto& s = spec(kind);
  return {s.width_cm / 100.0, s.height_cm / 100.0};
}

GridGeometry generatedGeometry(MapKind kind, double resolution_m) {
  const auto& s = spec(kind);
  const double res = resolution_m == 0.0 ? s.default_res : resolution_m;
  if (!std::isfinite(res) || !(res > 0) || res > s.coarsest_res) {
    throw InputError("resolution for a generated " + std::string(s.name) +
                     " map: expected a value in (0, " + formatNumber(s.coarsest_res) + "] m, got " +
                     formatNumber(res));
  }
  const double w = std::ceil(s.width_cm / (res * 100.0) - 1e-9);
  const double h = std::ceil(s.height_cm / (res * 100.0) - 1e-9);
  if (w * h > static_cast<double>(std::numeric_limits<int>::max())) {
    throw InputError("resolution " + formatNumber(res) + " m gives a " + std::string(s.name) +
                     " map too large to build");
  }
  GridGeometry g;
  g.resolution = res;
  g.width = static_cast<int>(w);
  g.height = static_cast<int>(h);
  return g;
}

TruthMap generateMap(MapKind kind, std::uint64_t seed, double resolution_m) {
  const KindSpec& k = spec(kind);
  const GridGeometry g = generatedGeometry(kind, resolution_m);
  if (g.size() > kDefaultMaxCells) {
    throw InputError("a " + std::string(k.name) + " map at " + formatNumber(g.resolution) +
                     " m has " + std::to_string(g.size()) + " cells, above the limit of " +
                     std::to_string(kDefaultMaxCells));
  }
  // Each kind draws from its own stream, so one seed gives unrelated maps of each kind,
  // except that both office kinds share the layout stream: office-cluttered with seed N is
  // office-empty with seed N plus furniture.
  const MapKind stream = kind == MapKind::OfficeCluttered ? MapKind::OfficeEmpty : kind;
  MapRng rng(seed ^ (0xD1B54A32D192ED03ull * (static_cast<std::uint64_t>(stream) + 1)));
  Canvas canvas(g, CellState::Occupied);
  switch (kind) {
    case MapKind::Simple:
      generateSimple(rng, canvas, k);
      break;
    case MapKind::OfficeEmpty:
      generateOffice(rng, canvas, k, false);
      break;
    case MapKind::OfficeCluttered:
      generateOffice(rng, canvas, k, true);
      break;
    case MapKind::CampusRoads:
      generateCampusRoads(rng, canvas, k);
      break;
    case MapKind::CampusBuildings:
      generateCampusBuildings(rng, canvas, k);
      break;
  }
  TruthMap map = std::move(canvas.map());
  keepMainFreeRegion(map, kGeneratorRobotRadiusM);
  return map;
}

}  // namespace exsim
