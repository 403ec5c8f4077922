#include "py_selector.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <map>
#include <memory>

#include "grid/error.h"
#include "py_context.h"

namespace exsim::py {

namespace {

// The Python factories by strategy id. Leaked on purpose: the registry that refers to them
// is a process-wide static, destroyed after the interpreter, when no Python object may be
// released any more. Only touched with the GIL held.
std::map<std::string, pyb::object*>& factories() {
  static auto* m = new std::map<std::string, pyb::object*>();
  return *m;
}

// The Python exception being handled, as text with its traceback.
std::string formatPythonError(pyb::error_already_set& e) {
  try {
    pyb::object tb = pyb::module_::import("traceback");
    pyb::object lines = tb.attr("format_exception")(e.type(), e.value(), e.trace());
    return pyb::str("").attr("join")(lines).cast<std::string>();
  } catch (...) {
    return e.what();
  }
}

Cell toCell(pyb::handle h, const GridGeometry& g, const char* what) {
  try {
    auto seq = h.cast<std::vector<long long>>();
    if (seq.size() == 2) {
      const Cell c{static_cast<int>(seq[0]), static_cast<int>(seq[1])};
      if (g.contains(c)) return c;
      throw SelectorError(std::string(what) + " (" + std::to_string(seq[0]) + ", " +
                          std::to_string(seq[1]) + ") lies outside the map (" +
                          std::to_string(g.width) + " x " + std::to_string(g.height) + " cells)");
    }
  } catch (const pyb::cast_error&) {
  }
  throw SelectorError(std::string(what) + ": expected a cell (i, j) of two integers, got " +
                      pyb::repr(h).cast<std::string>());
}

// A goal selector whose choose() is a Python object's.
class PythonSelector final : public GoalSelector {
 public:
  PythonSelector(std::string id, pyb::object obj) : id_(std::move(id)), obj_(std::move(obj)) {}
  ~PythonSelector() override {
    pyb::gil_scoped_acquire gil;
    obj_ = pyb::object();
  }

  std::optional<Goal> choose(GoalContext& context) override {
    pyb::gil_scoped_acquire gil;
    auto* ctx = new PyContext(&context);
    pyb::object handle = pyb::cast(ctx, pyb::return_value_policy::take_ownership);
    pyb::object result;
    try {
      result = obj_.attr("choose")(handle);
    } catch (pyb::error_already_set& e) {
      ctx->invalidate();
      const std::string text = formatPythonError(e);
      throw SelectorError("strategy '" + id_ + "': choose() raised:\n" + text);
    }
    ctx->invalidate();
    if (result.is_none()) return std::nullopt;
    const GridGeometry& g = context.knowledge().geometry();
    const std::string what = "strategy '" + id_ + "': choose() returned";
    // (i, j), or ((i, j), (fi, fj)): the goal and the frontier cell it looks into.
    if (pyb::isinstance<pyb::sequence>(result) && pyb::len(result) == 2 &&
        pyb::isinstance<pyb::sequence>(result[pyb::int_(0)]) &&
        !pyb::isinstance<pyb::str>(result)) {
      const Cell cell = toCell(result[pyb::int_(0)], g, what.c_str());
      const Cell frontier = toCell(result[pyb::int_(1)], g, what.c_str());
      return Goal{cell, frontier};
    }
    const Cell cell = toCell(result, g, what.c_str());
    return Goal{cell, cell};
  }

 private:
  std::string id_;
  pyb::object obj_;
};

bool sameSpecs(const std::vector<StrategyParamSpec>& a, const std::vector<StrategyParamSpec>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].key != b[i].key || a[i].default_value != b[i].default_value || a[i].min != b[i].min ||
        a[i].max != b[i].max)
      return false;
  }
  return true;
}

}  // namespace

void registerPythonStrategy(const std::string& id, const std::string& description,
                            const std::string& selector_name, TimingPolicy timing,
                            const std::vector<StrategyParamSpec>& params, pyb::object factory) {
  StrategyRegistry& reg = strategyRegistry();
  auto& fs = factories();
  if (reg.contains(id)) {
    if (fs.count(id) == 0)
      throw InputError("strategy '" + id + "' is a built-in strategy; pick another id");
    const StrategyInfo& info = reg.info(id);
    if (info.timing.stop_at_goal != timing.stop_at_goal ||
        info.timing.replan_when_goal_explored != timing.replan_when_goal_explored ||
        !sameSpecs(info.params, params))
      throw InputError("strategy '" + id +
                       "' is already registered with other timing or params; the registry "
                       "keeps an id's settings for the process, pick another id");
    *fs[id] = std::move(factory);
    return;
  }
  if (id.empty() || id.find_first_of(" \t.=,") != std::string::npos)
    throw InputError("strategy id '" + id + "': expected a non-empty name without spaces, dots, "
                     "'=' or ','");
  fs[id] = new pyb::object(std::move(factory));
  StrategyInfo info;
  info.id = id;
  info.description = description;
  info.selector = selector_name;
  info.timing = timing;
  info.params = params;
  reg.addSelector(std::move(info), [id](const StrategyParams& p) -> std::unique_ptr<GoalSelector> {
    pyb::gil_scoped_acquire gil;
    pyb::dict values;
    for (const auto& [k, v] : p.values) values[pyb::str(k)] = v;
    pyb::object obj;
    try {
      obj = (*factories().at(id))(values);
    } catch (pyb::error_already_set& e) {
      throw SelectorError("strategy '" + id + "': making its selector raised:\n" +
                          formatPythonError(e));
    }
    return std::make_unique<PythonSelector>(id, std::move(obj));
  });
}

const char* callerGoalStatusName(CallerGoalStatus s) {
  switch (s) {
    case CallerGoalStatus::None:
      return "none";
    case CallerGoalStatus::Pending:
      return "pending";
    case CallerGoalStatus::Following:
      return "following";
    case CallerGoalStatus::Reached:
      return "reached";
    case CallerGoalStatus::Replanned:
      return "replanned";
    case CallerGoalStatus::Abandoned:
      return "abandoned";
    case CallerGoalStatus::Unreachable:
      return "unreachable";
  }
  return "none";
}

void CallerStrategy::setGoal(Cell cell) {
  goal_ = cell;
  pending_ = true;
  wheels_ = false;
  status_ = CallerGoalStatus::Pending;
}

bool CallerStrategy::reachable(const StrategyView& view) {
  // The same search the simulation runs next for the goal (pathToCell from the robot's
  // cell): a goal no path reaches is reported here instead of being planned (the simulation
  // would give it up and ask again, and with no other goal it would end the run).
  const GridGeometry& g = view.knowledge.geometry();
  const FrontierSearchResult r =
      pathToCell(view.knowledge, g.toCell(view.pose.x, view.pose.y), *goal_, ws_, search_);
  return r.found;
}

StrategyAction CallerStrategy::decide(const StrategyView& view) {
  const StrategyEvents& e = view.events;
  asked_ = false;
  if (pending_) {
    pending_ = false;
    scanning_at_goal_ = false;
    if (!reachable(view)) {
      active_ = false;
      status_ = CallerGoalStatus::Unreachable;
      return StrategyAction::Continue;
    }
    active_ = true;
    status_ = CallerGoalStatus::Following;
    return StrategyAction::Replan;
  }
  if (scanning_at_goal_) {
    if (e.scan_finished) {
      scanning_at_goal_ = false;
      active_ = false;
      status_ = CallerGoalStatus::Reached;
    }
    return StrategyAction::Continue;
  }
  if (!active_) return StrategyAction::Continue;
  if (e.goal_abandoned) {
    active_ = false;
    status_ = CallerGoalStatus::Abandoned;
    return StrategyAction::StopAndScan;  // stops following the given-up goal
  }
  if (e.contact || e.path_blocked || e.follow_failed) {
    if (!reachable(view)) {
      active_ = false;
      status_ = CallerGoalStatus::Unreachable;
      return StrategyAction::StopAndScan;
    }
    status_ = CallerGoalStatus::Replanned;
    return StrategyAction::Replan;
  }
  if (e.goal_reached || (e.held_near_goal && stop_at_goal_)) {
    if (stop_at_goal_) {
      scanning_at_goal_ = true;
      return StrategyAction::StopAndScan;
    }
    active_ = false;
    status_ = CallerGoalStatus::Reached;
    return StrategyAction::Continue;
  }
  return StrategyAction::Continue;
}

std::optional<Goal> CallerStrategy::Selector::choose(GoalContext&) {
  // Asked once per plan; a second ask in the same decision means the goal was unreachable.
  if (!s_.goal_ || s_.asked_) return std::nullopt;
  s_.asked_ = true;
  return Goal{*s_.goal_, *s_.goal_};
}

}  // namespace exsim::py
