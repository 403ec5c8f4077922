#pragma once

// Whole files in tests, as bytes: written with their folders, read back as one string.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace exsim_test {

/// Writes 'bytes' to 'path' as is (replacing it), creating the folders on the way.
inline void writeFile(const std::string& path, const std::string& bytes) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

/// The whole file at 'path' ("" if it cannot be read).
inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace exsim_test
