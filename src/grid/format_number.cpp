#include "grid/format_number.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace exsim {

std::string formatNumber(double v) {
  char buf[64];
  // Whole numbers as a person writes them ("30", "3600", "10000000", not "3e+01"), up to
  // where doubles stop holding every integer; everything else the shortest text that reads
  // back as exactly 'v' ("0.05", "1e-07"), which std::to_chars finds without trying
  // precisions one by one.
  const bool whole = std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15;
  const auto [end, ec] = whole ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed)
                               : std::to_chars(buf, buf + sizeof buf, v);
  if (ec != std::errc()) return "nan";
  return std::string(buf, end);
}

std::string formatFixed(double v, int digits) {
  // The largest double has 309 digits before the point.
  char buf[309 + 2 + 17 + 1];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, digits);
  if (ec != std::errc()) return "nan";
  return std::string(buf, end);
}

}  // namespace exsim
