#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "robot/diff_drive.h"
#include "robot/robot_config.h"

namespace exsim {

/// The keys the operator drives with, by name in input scripts.
enum class ViewerKey { Up, Down, Left, Right, W, A, S, D, Space, F, Enter };

/// The key named 'name' ("Up", "left", "W", "Space", "F", "Enter" or "Return"; any case).
std::optional<ViewerKey> viewerKeyFromName(std::string_view name);
/// The canonical name of 'key' ("Up", "Space", ...).
const char* viewerKeyName(ViewerKey key);

/// How held keys become the operator's command. Defaults give a hand-drivable robot.
struct OperatorControlConfig {
  /// Forward (or backward) speed while Up/W (Down/S) is held; 0 = the robot's cruise speed.
  /// [Limit: >= 0, capped at V_m] [Units: m/s]
  double forward_mps = 0.0;
  /// Turn rate while Left/A (Right/D) is held, lowered so that both wheels stay within V_m at
  /// the current forward speed. [Limit: > 0] [Units: rad/s]
  double turn_rate_rps = 1.5;
};

/// The command for these held directions: u = (forward - back) * speed, omega = (left -
/// right) * rate with rate <= (V_m - |u|) / b, so |u| + b |omega| <= V_m (both wheels bounded).
BodyTwist operatorCommand(bool forward, bool back, bool left, bool right, const RobotConfig& robot,
                          const OperatorControlConfig& control = {});

/// The operator's keyboard state: arrows and WASD drive while held, Space stops (held keys
/// count again only once pressed again), F or Enter asks to finish the run.
class OperatorInput {
 public:
  /// A key went down (Space and F/Enter act at once; the others are held).
  void press(ViewerKey key);
  /// A key went up.
  void release(ViewerKey key);
  /// The command for the keys held now.
  BodyTwist command(const RobotConfig& robot, const OperatorControlConfig& control = {}) const;
  /// True once F or Enter has been pressed.
  bool finishRequested() const { return finish_; }

 private:
  bool up_ = false, down_ = false, left_ = false, right_ = false;
  bool w_ = false, s_ = false, a_ = false, d_ = false;
  bool finish_ = false;
};

}  // namespace exsim
