#include "viewer/input_script.h"

#include <gtest/gtest.h>

#include <string>

#include "grid/error.h"

namespace exsim {
namespace {

std::string errorOf(const std::string& text) {
  try {
    parseInputScript(text, "keys.txt");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(InputScript, ParsesTheDocumentedExample) {
  const auto ev = parseInputScript(
      "0.0 down Up\n3.0 up Up\n3.0 down Left\n4.0 up Left\n6.0 down F\n", "keys.txt");
  ASSERT_EQ(ev.size(), 5u);
  EXPECT_DOUBLE_EQ(ev[0].time_s, 0.0);
  EXPECT_TRUE(ev[0].down);
  EXPECT_EQ(ev[0].key, ViewerKey::Up);
  EXPECT_DOUBLE_EQ(ev[1].time_s, 3.0);
  EXPECT_FALSE(ev[1].down);
  EXPECT_EQ(ev[2].key, ViewerKey::Left);
  EXPECT_EQ(ev[4].key, ViewerKey::F);
  EXPECT_EQ(ev[4].line, 5);
}

TEST(InputScript, BlankLinesAndCommentsAreSkippedAndLinesCounted) {
  const auto ev = parseInputScript("# drive\n\n  1.5 down w   # forward\n\t\n2 up W\n", "k");
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[0].line, 3);
  EXPECT_EQ(ev[0].key, ViewerKey::W);
  EXPECT_DOUBLE_EQ(ev[0].time_s, 1.5);
  EXPECT_EQ(ev[1].line, 5);
}

TEST(InputScript, BadLinesNameTheFileAndTheLine) {
  struct Case {
    const char* text;
    const char* where;
    const char* why;
  };
  const Case cases[] = {
      {"1.0 down Up\nsoon down Up\n", "keys.txt:2:", "time 'soon'"},
      {"-1 down Up\n", "keys.txt:1:", "time '-1'"},
      {"1.0x down Up\n", "keys.txt:1:", "time '1.0x'"},
      {"nan down Up\n", "keys.txt:1:", "time 'nan'"},
      {"\n\n2.0 press Up\n", "keys.txt:3:", "action 'press'"},
      {"1.0 down Q\n", "keys.txt:1:", "unknown key 'Q'"},
      {"1.0 down\n", "keys.txt:1:", "too few fields"},
      {"1.0 down Up now\n", "keys.txt:1:", "unexpected 'now'"},
      {"2.0 down Up\n1.0 up Up\n", "keys.txt:2:", "goes back"},
  };
  for (const Case& c : cases) {
    const std::string e = errorOf(c.text);
    EXPECT_EQ(e.rfind(c.where, 0), 0u) << c.text << " -> " << e;
    EXPECT_NE(e.find(c.why), std::string::npos) << c.text << " -> " << e;
    EXPECT_NE(e.find("TIME down|up KEY"), std::string::npos) << e;
  }
}

TEST(InputScript, MissingFileIsAnInputErrorNamingIt) {
  try {
    loadInputScript("/nonexistent/keys.txt");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/keys.txt"), std::string::npos);
  }
}

TEST(InputScriptPlayer, AppliesEachEventOnceWhenItsTimeHasCome) {
  InputScriptPlayer p(parseInputScript("0 down Up\n1.0 up Up\n1.0 down Left\n2.5 down F\n", "k"));
  OperatorInput in;
  const RobotConfig robot;
  EXPECT_EQ(p.applyDue(0.0, in), 1u);
  EXPECT_DOUBLE_EQ(in.command(robot).u, 0.5);
  EXPECT_EQ(p.applyDue(0.99, in), 0u);
  EXPECT_DOUBLE_EQ(in.command(robot).u, 0.5);
  // Two events at 1.0 s, due at exactly that time (a tick boundary computed as k * dt).
  EXPECT_EQ(p.applyDue(72 * (1.0 / 72.0), in), 2u);
  EXPECT_DOUBLE_EQ(in.command(robot).u, 0.0);
  EXPECT_DOUBLE_EQ(in.command(robot).omega, 1.5);
  EXPECT_FALSE(p.done());
  EXPECT_EQ(p.applyDue(1.5, in), 0u);
  EXPECT_EQ(p.applyDue(10.0, in), 1u);
  EXPECT_TRUE(in.finishRequested());
  EXPECT_TRUE(p.done());
  EXPECT_EQ(p.applyDue(20.0, in), 0u);
}

}  // namespace
}  // namespace exsim
