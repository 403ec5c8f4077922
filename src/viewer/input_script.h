#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "viewer/operator_input.h"

namespace exsim {

/// One timed key event of an input script.
struct ScriptedKey {
  /// When it happens, in simulated time. [Units: s]
  double time_s = 0.0;
  /// Pressed (true) or released.
  bool down = true;
  ViewerKey key = ViewerKey::Up;
  /// 1-based line in the script, for messages.
  int line = 0;
};

/// Parses an input script: one event per line, "TIME down|up KEY" (e.g. "3.0 down Left"),
/// times in simulated seconds, finite, >= 0 and not decreasing; blank lines and text after
/// '#' are ignored. Throws InputError naming 'where', the line and what was expected.
std::vector<ScriptedKey> parseInputScript(const std::string& text, const std::string& where);

/// Reads and parses the script file at 'path' (InputError if unreadable or bad).
std::vector<ScriptedKey> loadInputScript(const std::string& path);

/// Replays a script against simulated time: hands out the events that are due.
class InputScriptPlayer {
 public:
  explicit InputScriptPlayer(std::vector<ScriptedKey> events) : events_(std::move(events)) {}
  /// Applies to 'input' every event with time <= 'time_s' not applied yet; returns how many.
  std::size_t applyDue(double time_s, OperatorInput& input);
  /// True once every event has been applied.
  bool done() const { return next_ >= events_.size(); }

 private:
  std::vector<ScriptedKey> events_;
  std::size_t next_ = 0;
};

}  // namespace exsim
