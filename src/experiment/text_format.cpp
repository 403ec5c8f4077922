#include "experiment/text_format.h"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <filesystem>

namespace exsim {

std::string formatText(const char* format, ...) {
  char buf[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  return buf;
}

std::string joinText(const std::vector<std::string>& items, const char* separator) {
  std::string s;
  for (const auto& x : items) s += (s.empty() ? "" : separator) + x;
  return s;
}

std::string mapStemOf(const std::string& map) {
  return std::filesystem::path(map).stem().string();
}

double sampleMean(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  double s = 0;
  for (const double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double sampleMedian(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace exsim
