#include "viewer/operator_input.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <utility>

namespace exsim {

namespace {

constexpr std::array<std::pair<const char*, ViewerKey>, 11> kKeyNames{{
    {"Up", ViewerKey::Up},
    {"Down", ViewerKey::Down},
    {"Left", ViewerKey::Left},
    {"Right", ViewerKey::Right},
    {"W", ViewerKey::W},
    {"A", ViewerKey::A},
    {"S", ViewerKey::S},
    {"D", ViewerKey::D},
    {"Space", ViewerKey::Space},
    {"F", ViewerKey::F},
    {"Enter", ViewerKey::Enter},
}};

bool equalNoCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  }
  return true;
}

}  // namespace

std::optional<ViewerKey> viewerKeyFromName(std::string_view name) {
  for (const auto& [n, k] : kKeyNames) {
    if (equalNoCase(name, n)) return k;
  }
  // SDL calls Enter "Return"; accept both.
  if (equalNoCase(name, "Return")) return ViewerKey::Enter;
  return std::nullopt;
}

const char* viewerKeyName(ViewerKey key) {
  for (const auto& [n, k] : kKeyNames) {
    if (k == key) return n;
  }
  return "?";
}

BodyTwist operatorCommand(bool forward, bool back, bool left, bool right, const RobotConfig& robot,
                          const OperatorControlConfig& control) {
  const double vm = robot.max_wheel_speed_mps;
  const double speed =
      std::min(vm, control.forward_mps > 0.0 ? control.forward_mps : robot.cruise_speed_mps);
  const double u = (static_cast<int>(forward) - static_cast<int>(back)) * speed;
  // The turn rate the wheels have left at this forward speed: |u| + b|omega| <= V_m.
  const double rate = std::min(control.turn_rate_rps, (vm - std::abs(u)) / robot.half_axle_m);
  const double omega = (static_cast<int>(left) - static_cast<int>(right)) * std::max(0.0, rate);
  return {u, omega};
}

void OperatorInput::press(ViewerKey key) {
  switch (key) {
    case ViewerKey::Up:
      up_ = true;
      break;
    case ViewerKey::Down:
      down_ = true;
      break;
    case ViewerKey::Left:
      left_ = true;
      break;
    case ViewerKey::Right:
      right_ = true;
      break;
    case ViewerKey::W:
      w_ = true;
      break;
    case ViewerKey::S:
      s_ = true;
      break;
    case ViewerKey::A:
      a_ = true;
      break;
    case ViewerKey::D:
      d_ = true;
      break;
    case ViewerKey::Space:
      // A stop forgets what is held, so a key still down does not restart the robot.
      up_ = down_ = left_ = right_ = w_ = s_ = a_ = d_ = false;
      break;
    case ViewerKey::F:
    case ViewerKey::Enter:
      finish_ = true;
      break;
  }
}

void OperatorInput::release(ViewerKey key) {
  switch (key) {
    case ViewerKey::Up:
      up_ = false;
      break;
    case ViewerKey::Down:
      down_ = false;
      break;
    case ViewerKey::Left:
      left_ = false;
      break;
    case ViewerKey::Right:
      right_ = false;
      break;
    case ViewerKey::W:
      w_ = false;
      break;
    case ViewerKey::S:
      s_ = false;
      break;
    case ViewerKey::A:
      a_ = false;
      break;
    case ViewerKey::D:
      d_ = false;
      break;
    case ViewerKey::Space:
    case ViewerKey::F:
    case ViewerKey::Enter:
      break;
  }
}

BodyTwist OperatorInput::command(const RobotConfig& robot,
                                 const OperatorControlConfig& control) const {
  return operatorCommand(up_ || w_, down_ || s_, left_ || a_, right_ || d_, robot, control);
}

}  // namespace exsim
