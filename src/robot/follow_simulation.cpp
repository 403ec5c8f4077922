#include "robot/follow_simulation.h"

#include <cmath>

#include "robot/path_following.h"

namespace exsim {

namespace {

// The cross-track error near the target: a window around s keeps a self-crossing path (a
// figure eight) from reporting the other lap.
double lateralError(const ReferencePath& path, double s, const Pose2& pose, double window) {
  const Vec2 p{pose.x, pose.y};
  const double q = projectNear(path, p, s - window, s + window);
  return signedOffset(path, q, p);
}

}  // namespace

FollowRun simulateFollowing(const ReferencePath& path, const Pose2& start, const RobotConfig& robot,
                            const ControllerConfig& controller, double dt_s, double time_limit_s) {
  PathFollower follower(robot, controller);
  DiffDrive drive(robot, start);
  follower.setPath(path, start);
  FollowRun run;
  const long ticks = static_cast<long>(std::ceil(time_limit_s / dt_s - 1e-9));
  run.samples.reserve(static_cast<std::size_t>(std::min(ticks, 1000000L)) + 1);
  const double window = 1.0 + 2.0 * robot.radius_m;
  for (long k = 0; k < ticks; ++k) {
    const double t = k * dt_s;
    const Pose2 pose = drive.pose();
    const FollowCommand cmd = follower.step(pose, dt_s);
    if (cmd.finished) {
      run.finished = true;
      run.time_s = t;
      break;
    }
    FollowSample sample;
    sample.t_s = t;
    sample.pose = pose;
    sample.lateral_error_m = lateralError(path, follower.abscissa(), pose, window);
    sample.abscissa_m = follower.abscissa();
    sample.mode = cmd.mode;
    sample.wheels = drive.step(cmd.wheels, dt_s);
    run.samples.push_back(sample);
    run.time_s = t + dt_s;
  }
  run.stats = follower.stats();
  run.distance_m = drive.distance_m();
  run.final_pose = drive.pose();
  const Vec2 end = path.back();
  run.final_goal_distance_m = std::hypot(run.final_pose.x - end.x, run.final_pose.y - end.y);
  run.final_lateral_error_m = lateralError(path, follower.abscissa(), run.final_pose, window);
  return run;
}

}  // namespace exsim
