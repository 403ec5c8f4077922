#include "reference/lemon_tsp.h"

#include <lemon/christofides_tsp.h>
#include <lemon/full_graph.h>
#include <lemon/greedy_tsp.h>
#include <lemon/insertion_tsp.h>
#include <lemon/opt2_tsp.h>

namespace exsim::detail {

namespace {

using Cost = lemon::FullGraph::EdgeMap<double>;

template <class Heuristic>
TspCycle improved(const lemon::FullGraph& g, const Cost& cost, const char* name) {
  Heuristic h(g, cost);
  h.run();
  lemon::Opt2Tsp<Cost> opt(g, cost);
  opt.run(h.tourNodes());
  TspCycle c;
  c.name = name;
  for (const auto& n : opt.tourNodes()) c.nodes.push_back(g.id(n));
  return c;
}

}  // namespace

std::vector<TspCycle> lemonTspCycles(const std::vector<std::vector<double>>& cost) {
  const int n = static_cast<int>(cost.size());
  lemon::FullGraph g(n);
  Cost c(g);
  for (lemon::FullGraph::EdgeIt e(g); e != lemon::INVALID; ++e)
    c[e] = cost[static_cast<std::size_t>(g.id(g.u(e)))][static_cast<std::size_t>(g.id(g.v(e)))];
  return {improved<lemon::ChristofidesTsp<Cost>>(g, c, "lemon christofides + 2-opt"),
          improved<lemon::InsertionTsp<Cost>>(g, c, "lemon farthest insertion + 2-opt"),
          improved<lemon::GreedyTsp<Cost>>(g, c, "lemon greedy + 2-opt")};
}

}  // namespace exsim::detail
