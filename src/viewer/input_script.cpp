#include "viewer/input_script.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "grid/error.h"

namespace exsim {

namespace {

// A tiny tolerance so that events at the tick a time falls on are not a tick late.
constexpr double kDueEpsilon_s = 1e-9;

}  // namespace

std::vector<ScriptedKey> parseInputScript(const std::string& text, const std::string& where) {
  std::vector<ScriptedKey> out;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  double last_time = 0.0;
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string line = raw.substr(0, raw.find('#'));
    std::istringstream fields(line);
    std::string time_text, action, key_name, extra;
    if (!(fields >> time_text)) continue;  // blank or comment only
    const auto fail = [&](const std::string& what) {
      throw InputError(where + ":" + std::to_string(line_no) + ": " + what +
                       " (expected 'TIME down|up KEY', e.g. '3.0 down Left')");
    };
    if (!(fields >> action >> key_name)) fail("too few fields");
    if (fields >> extra) fail("unexpected '" + extra + "' after the key");
    ScriptedKey ev;
    ev.line = line_no;
    std::size_t used = 0;
    try {
      ev.time_s = std::stod(time_text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != time_text.size() || !std::isfinite(ev.time_s) || ev.time_s < 0.0)
      fail("time '" + time_text + "' is not a number of seconds >= 0");
    if (ev.time_s < last_time)
      fail("time " + time_text + " goes back (events must be in time order)");
    last_time = ev.time_s;
    if (action == "down") {
      ev.down = true;
    } else if (action == "up") {
      ev.down = false;
    } else {
      fail("action '" + action + "' is neither 'down' nor 'up'");
    }
    const auto key = viewerKeyFromName(key_name);
    if (!key)
      fail("unknown key '" + key_name + "' (keys: Up Down Left Right W A S D Space F Enter)");
    ev.key = *key;
    out.push_back(ev);
  }
  return out;
}

std::vector<ScriptedKey> loadInputScript(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError("cannot read input script '" + path + "'");
  std::ostringstream text;
  text << f.rdbuf();
  return parseInputScript(text.str(), path);
}

std::size_t InputScriptPlayer::applyDue(double time_s, OperatorInput& input) {
  std::size_t n = 0;
  while (next_ < events_.size() && events_[next_].time_s <= time_s + kDueEpsilon_s) {
    const ScriptedKey& e = events_[next_++];
    if (e.down) {
      input.press(e.key);
    } else {
      input.release(e.key);
    }
    ++n;
  }
  return n;
}

}  // namespace exsim
