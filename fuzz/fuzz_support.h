#pragma once

// Shared by the fuzz targets: a scratch directory per process (on tmpfs when there is one),
// files written into it, and inputs split into parts at NUL bytes.
#include <stdlib.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

namespace exsim_fuzz {

/// The process's scratch directory, made on first use and removed at exit.
inline const std::filesystem::path& scratchDir() {
  struct Dir {
    std::filesystem::path path;
    Dir() {
      std::error_code ec;
      std::filesystem::path base = std::filesystem::is_directory("/dev/shm", ec)
                                       ? std::filesystem::path("/dev/shm")
                                       : std::filesystem::temp_directory_path();
      std::string tmpl = (base / "exsim_fuzz_XXXXXX").string();
      if (::mkdtemp(tmpl.data())) path = tmpl;
    }
    ~Dir() {
      std::error_code ec;
      if (!path.empty()) std::filesystem::remove_all(path, ec);
    }
  };
  static const Dir dir;
  return dir.path;
}

/// Writes 'bytes' to scratchDir()/name (replacing it) and returns the path.
inline std::string writeScratch(const std::string& name, const std::string& bytes) {
  const std::string path = (scratchDir() / name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

/// Removes scratchDir()/name if it exists.
inline void removeScratch(const std::string& name) {
  std::error_code ec;
  std::filesystem::remove_all(scratchDir() / name, ec);
}

/// The input split at its first 'parts - 1' NUL bytes (missing parts are empty).
inline std::vector<std::string> splitParts(const std::uint8_t* data, std::size_t size,
                                           std::size_t parts) {
  // Whole parts at a time (memchr), not a byte at a time: with the coverage instrumentation a
  // push_back per byte took a fifth of run_csv's time.
  std::vector<std::string> out(parts);
  if (size == 0) return out;
  const auto* p = reinterpret_cast<const char*>(data);
  const char* end = p + size;
  for (std::size_t k = 0; k < parts && p != nullptr; ++k) {
    const auto* nul =
        k + 1 < parts
            ? static_cast<const char*>(std::memchr(p, 0, static_cast<std::size_t>(end - p)))
            : nullptr;
    out[k].assign(p, nul ? nul : end);
    p = nul ? nul + 1 : nullptr;
  }
  return out;
}

}  // namespace exsim_fuzz
