#include "py_context.h"

#include <pybind11/stl.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "grid/error.h"

namespace exsim::py {

pyb::array_t<std::int32_t> PyRegion::cells() const {
  pyb::array_t<std::int32_t> a({static_cast<pyb::ssize_t>(flat.size()), pyb::ssize_t{2}});
  auto v = a.mutable_unchecked<2>();
  const auto w = static_cast<std::uint32_t>(width);
  for (std::size_t k = 0; k < flat.size(); ++k) {
    v(static_cast<pyb::ssize_t>(k), 0) = static_cast<std::int32_t>(flat[k] % w);
    v(static_cast<pyb::ssize_t>(k), 1) = static_cast<std::int32_t>(flat[k] / w);
  }
  a.attr("setflags")(pyb::arg("write") = false);
  return a;
}

pyb::list makeRegions(const std::vector<FrontierRegionInfo>& infos, int width) {
  pyb::list out;
  for (const FrontierRegionInfo& r : infos) {
    PyRegion p;
    p.id = r.id;
    p.size = r.size();
    p.centroid = pyb::make_tuple(r.centroid.x, r.centroid.y);
    p.nearest_cell = pyb::make_tuple(r.nearest_cell.x, r.nearest_cell.y);
    p.flat = r.cells;
    p.width = width;
    out.append(pyb::cast(std::move(p)));
  }
  return out;
}

GoalContext& PyContext::ctx() const {
  if (c_ == nullptr)
    throw std::runtime_error("exsim.GoalContext is valid only during the choose() call it is "
                             "passed to");
  return *c_;
}

pyb::list PyContext::regions() {
  if (!regions_) {
    GoalContext& c = ctx();
    regions_ = makeRegions(c.frontierRegions(), c.knowledge().geometry().width);
  }
  return regions_.cast<pyb::list>();
}

pyb::array PyContext::knowledge() {
  if (!knowledge_) {
    const KnowledgeMap& k = ctx().knowledge();
    const GridGeometry& g = k.geometry();
    pyb::array_t<std::uint8_t> a({static_cast<pyb::ssize_t>(g.height),
                                  static_cast<pyb::ssize_t>(g.width)});
    std::memcpy(a.mutable_data(), k.states().data().data(), g.size());
    a.attr("setflags")(pyb::arg("write") = false);
    knowledge_ = a;
  }
  return knowledge_.cast<pyb::array>();
}

Cell PyContext::cell(pyb::handle h) const {
  const GridGeometry& g = ctx().knowledge().geometry();
  std::vector<long long> v;
  try {
    v = h.cast<std::vector<long long>>();
  } catch (const pyb::cast_error&) {
  }
  if (v.size() != 2)
    throw InputError("cell " + pyb::repr(h).cast<std::string>() +
                     ": expected (i, j), two integers (column, row)");
  const Cell c{static_cast<int>(v[0]), static_cast<int>(v[1])};
  if (!g.contains(c))
    throw InputError("cell (" + std::to_string(v[0]) + ", " + std::to_string(v[1]) +
                     ") lies outside the map (" + std::to_string(g.width) + " x " +
                     std::to_string(g.height) + " cells)");
  return c;
}

void bindContext(pyb::module_& m) {
  pyb::class_<PyRegion>(m, "FrontierRegion",
                        "A group of 8-connected valid frontier cells that may be a goal.")
      .def_readonly("id", &PyRegion::id, "Index in the decision's list of regions.")
      .def_readonly("size", &PyRegion::size, "Number of cells.")
      .def_readonly("centroid", &PyRegion::centroid, "Mean of the cells' centres (x, y) in m.")
      .def_readonly("nearest_cell", &PyRegion::nearest_cell,
                    "The region's cell (i, j) nearest to the robot in straight-line distance "
                    "(ties: the smallest flat index).")
      .def_property_readonly("cells", &PyRegion::cells,
                             "The cells as a read-only N x 2 int32 array of (i, j), ascending "
                             "by flat index j * width + i.")
      .def("__repr__", [](const PyRegion& r) {
        return "<FrontierRegion id=" + std::to_string(r.id) + " size=" + std::to_string(r.size) +
               " nearest_cell=" + pyb::repr(r.nearest_cell).cast<std::string>() + ">";
      });

  pyb::class_<PyContext>(m, "GoalContext", R"doc(
What a goal selector may ask about the decision at hand (the C++ GoalContext).

Passed to ``choose(self, ctx)``; valid only during that call. Cells are ``(i, j)``:
column i (x), row j (y), row 0 at the bottom; ``knowledge[j, i]`` is cell (i, j).
Everything is computed on demand and cached for the decision.
)doc")
      .def_property_readonly(
          "pose",
          [](const PyContext& p) {
            const Pose2 q = p.ctx().pose();
            return pyb::make_tuple(q.x, q.y, q.theta);
          },
          "The robot's pose (x, y, theta): m, m, rad.")
      .def_property_readonly(
          "time_s", [](const PyContext& p) { return p.ctx().timeS(); }, "Simulated time in s.")
      .def_property_readonly(
          "robot_cell",
          [](const PyContext& p) {
            const Cell c = p.ctx().robotCell();
            return pyb::make_tuple(c.x, c.y);
          },
          "The cell (i, j) holding the robot.")
      .def_property_readonly(
          "resolution", [](const PyContext& p) { return p.ctx().knowledge().geometry().resolution; },
          "Cell side in m.")
      .def_property_readonly("knowledge", &PyContext::knowledge,
                             "The knowledge map as a read-only H x W uint8 array (a copy made "
                             "once per decision): 0 unknown, 1 free, 2 occupied; row 0 at the "
                             "bottom, knowledge[j, i] is cell (i, j).")
      .def_property_readonly("frontier_regions", &PyContext::regions,
                             "The valid frontier regions that may be goals (list of "
                             "FrontierRegion), ordered by their smallest cell index.")
      .def(
          "path_distance",
          [](PyContext& p, pyb::handle cell, double within_m) {
            return p.ctx().pathDistance(p.cell(cell), within_m);
          },
          pyb::arg("cell"), pyb::arg("within_m") = std::numeric_limits<double>::infinity(),
          "Shortest-path distance in m from the robot to 'cell' over the planner's C-space "
          "(BFFPQ's step costs); for a frontier cell, to its nearest traversable neighbour plus "
          "that step. math.inf if unreachable or farther than within_m (the search stops there).")
      .def(
          "euclidean_distance",
          [](PyContext& p, pyb::handle cell) { return p.ctx().euclideanDistance(p.cell(cell)); },
          pyb::arg("cell"), "Straight-line distance in m from the robot to the cell's centre.")
      .def(
          "information_gain",
          [](PyContext& p, pyb::handle cell) { return p.ctx().informationGain(p.cell(cell)); },
          pyb::arg("cell"),
          "Unknown area in m^2 a 360 degree scan from the cell would see on the current "
          "knowledge map within the scanner's range. Cached per cell.")
      .def(
          "allowed",
          [](PyContext& p, pyb::handle cell) { return p.ctx().allowed(p.cell(cell)); },
          pyb::arg("cell"),
          "True if the cell may be a goal: inside the exploration area, not blacklisted.")
      .def(
          "closest_frontier",
          [](PyContext& p) -> pyb::object {
            const FrontierSearchResult& r = p.ctx().closestFrontier();
            if (!r.found) return pyb::none();
            pyb::dict d;
            d["goal"] = pyb::make_tuple(r.goal.x, r.goal.y);
            d["frontier"] = pyb::make_tuple(r.frontier.x, r.frontier.y);
            d["distance_m"] = r.distance_m;
            return d;
          },
          "The paper's BFFPQ (what the built-in 'closest' selector uses): a dict with 'goal' "
          "(the traversable cell to stand on), 'frontier' (the valid frontier cell next to "
          "it) and 'distance_m', or None. Return (d['goal'], d['frontier']) to go there.")
      .def(
          "cell_to_world",
          [](const PyContext& p, pyb::handle cell) {
            const Vec2 c = p.ctx().knowledge().geometry().cellCenter(p.cell(cell));
            return pyb::make_tuple(c.x, c.y);
          },
          pyb::arg("cell"), "The centre (x, y) in m of cell (i, j).")
      .def(
          "world_to_cell",
          [](const PyContext& p, double x, double y) {
            const Cell c = p.ctx().knowledge().geometry().toCell(x, y);
            return pyb::make_tuple(c.x, c.y);
          },
          pyb::arg("x"), pyb::arg("y"),
          "The cell (i, j) holding world point (x, y) in m (it may lie outside the map).");
}

}  // namespace exsim::py
