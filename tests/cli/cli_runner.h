#pragma once

// Runs the real exsim binary as a user would, for the CLI end-to-end tests.
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "support/file_io.h"
#include "support/temp_dir.h"

namespace exsim_cli_test {

/// What one invocation of exsim gave back.
struct CliRun {
  int code = -1;
  std::string out;
  std::string err;
};

/// Runs `exsim ARGS`, capturing stdout, stderr and the exit code (-1 if it did not exit).
inline CliRun runExsim(const std::string& args) {
  static std::atomic<int> counter{0};
  namespace fs = std::filesystem;
  const fs::path err_file =
      fs::temp_directory_path() /
      ("exsim_cli_err_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  const std::string cmd = std::string(EXSIM_BIN) + " " + args + " 2>" + err_file.string();
  CliRun r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream e(err_file);
  r.err.assign(std::istreambuf_iterator<char>(e), std::istreambuf_iterator<char>());
  fs::remove(err_file);
  return r;
}

using exsim_test::readFile;
using exsim_test::TempDir;
using exsim_test::writeFile;

/// 's' in single quotes for the shell.
inline std::string q(const std::string& s) {
  return "'" + s + "'";
}

/// Runs `ENV exsim ARGS` through the shell with stdout and stderr going to files in 'dir'
/// (so large outputs and binary data are safe), and reads them back.
inline CliRun exsim(const TempDir& dir, const std::string& args, const std::string& env = "") {
  const std::string out = dir.file("stdout.txt"), err = dir.file("stderr.txt");
  const std::string cmd =
      env + " '" + std::string(EXSIM_BIN) + "' " + args + " >'" + out + "' 2>'" + err + "'";
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readFile(out);
  r.err = readFile(err);
  return r;
}

}  // namespace exsim_cli_test
