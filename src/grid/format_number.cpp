#include "grid/format_number.h"

#include <cstdio>
#include <cstdlib>

namespace exsim {

std::string formatNumber(double v) {
  char buf[64];
  // Try increasing precision until the text parses back to the same double.
  for (int prec = 1; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, v);
    if (std::strtod(buf, nullptr) == v) return buf;
  }
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace exsim
