#pragma once

// Whole text files in tests: written with their folders, read back as one string.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace exsim_test {

/// Writes 'text' to 'path' (replacing it), creating the folders on the way.
inline void writeText(const std::string& path, const std::string& text) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  std::ofstream(path) << text;
}

/// The whole file at 'path' ("" if it cannot be read).
inline std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace exsim_test
