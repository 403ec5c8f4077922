#pragma once

#include <vector>

namespace exsim::detail {

/// One closed tour a LEMON heuristic found (node indices into the cost matrix) and its name.
struct TspCycle {
  std::vector<int> nodes;
  const char* name = "";
};

/// The tours of LEMON's Christofides, farthest insertion and greedy heuristics on the full
/// graph of the symmetric matrix 'cost', each improved by LEMON's 2-opt. This file is compiled
/// as C++17: LEMON 1.3 uses std::allocator members that C++20 removed.
std::vector<TspCycle> lemonTspCycles(const std::vector<std::vector<double>>& cost);

}  // namespace exsim::detail
