// `exsim view` and `exsim run --strategy operator` on bad input: all of it is refused before
// a window opens, so these run without a display.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string out;
};

// Runs exsim with 'args' (shell syntax), stderr joined to stdout, with no display at all.
Result runExsim(const std::string& args) {
  const std::string cmd =
      "env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(EXSIM_BIN) + " " + args + " 2>&1";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

fs::path writeScript(const std::string& name, const std::string& text) {
  const fs::path d = fs::temp_directory_path() / ("exsim_view_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  const fs::path f = d / name;
  std::ofstream(f) << text;
  return f;
}

TEST(RunCli, OperatorStrategyNeedsTheViewer) {
  const Result r = runExsim("run --map simple --strategy operator");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("exsim: error: strategy 'operator' is driven by hand"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("exsim view --operator"), std::string::npos) << r.out;
}

TEST(StrategiesCli, OperatorIsListed) {
  const Result r = runExsim("strategies");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("operator"), std::string::npos) << r.out;
}

TEST(ViewCli, BadInputScriptLineIsNamedWithFileAndLine) {
  const fs::path f = writeScript("bad.txt", "0.0 down Up\n3.0 sideways Up\n");
  const Result r = runExsim("view --map simple --operator --input-script '" + f.string() + "'");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("exsim: error: " + f.string() + ":2:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("'sideways'"), std::string::npos) << r.out;
}

TEST(ViewCli, InputScriptWithoutOperatorIsRefused) {
  const fs::path f = writeScript("ok.txt", "0.0 down Up\n");
  const Result r = runExsim("view --map simple --strategy cr --input-script '" + f.string() + "'");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("--operator"), std::string::npos) << r.out;
}

TEST(ViewCli, OperatorMayNotSeeTheGroundTruth) {
  const Result r = runExsim("view --map simple --operator --layers knowledge,truth");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("only the knowledge map"), std::string::npos) << r.out;
}

TEST(ViewCli, BadOptionsExitTwo) {
  for (const char* args :
       {"view --map simple --speed 0.5", "view --map simple --speed fast",
        "view --map simple --layers knowledge,waves", "view --map simple --screenshot x.png",
        "view --map simple --operator --strategy ssrg", "view --map simple --strategy nope",
        "view --map simple --width 100"}) {
    const Result r = runExsim(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
  }
}

}  // namespace
