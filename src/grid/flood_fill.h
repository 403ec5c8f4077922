#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace exsim {

/// Fills the connected set of cells holding 'seed' on a width x height grid (flat index
/// y * width + x), row span by row span: 'fresh(i)' says cell i belongs to the set and is
/// not marked yet, 'mark(i)' marks it; 'seed' must be fresh. 4-connected, or 8-connected
/// with 'eight'. Returns the number of cells marked. 'stack' is scratch (left empty).
template <class Fresh, class Mark>
std::size_t floodFillSpans(int width, int height, std::size_t seed, bool eight, Fresh&& fresh,
                           Mark&& mark, std::vector<std::uint32_t>& stack) {
  const auto w = static_cast<std::size_t>(width);
  const auto h = static_cast<std::size_t>(height);
  std::size_t count = 0;
  mark(seed);
  stack.push_back(static_cast<std::uint32_t>(seed));
  while (!stack.empty()) {
    const std::size_t s = stack.back();
    stack.pop_back();
    const std::size_t y = s / w, row = y * w;
    std::size_t x0 = s - row, x1 = x0;
    while (x0 > 0 && fresh(row + x0 - 1)) mark(row + --x0);
    while (x1 + 1 < w && fresh(row + x1 + 1)) mark(row + ++x1);
    count += x1 - x0 + 1;
    // The cells of the rows above and below that touch the span: one seed per span of fresh
    // cells among them (its own fill takes the rest of that span).
    const std::size_t lo = eight && x0 > 0 ? x0 - 1 : x0;
    const std::size_t hi = eight && x1 + 1 < w ? x1 + 1 : x1;
    for (int side = 0; side < 2; ++side) {
      if (side == 0 ? y == 0 : y + 1 >= h) continue;
      const std::size_t other = side == 0 ? row - w : row + w;
      bool in_span = false;
      for (std::size_t x = lo; x <= hi; ++x) {
        if (!fresh(other + x)) {
          in_span = false;
          continue;
        }
        if (in_span) continue;
        in_span = true;
        mark(other + x);
        stack.push_back(static_cast<std::uint32_t>(other + x));
      }
    }
  }
  return count;
}

}  // namespace exsim
