// exsim follow: the path-following controller on an empty plane, with a figure and metrics.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "grid/error.h"
#include "grid/parameter.h"
#include "render/plot.h"
#include "robot/corner_rounding.h"
#include "robot/follow_simulation.h"
#include "robot/path_following.h"
#include "robot/robot_config.h"

namespace exsim::cli {

namespace {

const char* kPathHelp =
    "line[:LENGTH] (from (0,0) along +x, default 10 m) | circle:R (one lap CCW, through the origin "
    "heading +x, centre (0,R)) | figure8:R (circle:R then the mirrored CW circle, centre (0,-R)) | "
    "polyline:x1,y1;x2,y2;... (corners rounded, see --corner-radius) | FILE.csv (x,y per line, "
    "header optional, corners rounded)";

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

bool parseDouble(const std::string& text, double& out) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  const char* b = t.data();
  const char* e = b + t.size();
  if (*b == '+') ++b;
  auto [ptr, ec] = std::from_chars(b, e, out);
  return ec == std::errc() && ptr == e && std::isfinite(out);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream is(s);
  while (std::getline(is, cur, sep)) out.push_back(cur);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

// "X,Y,THETA": metres and radians; THETA may end in "deg".
Pose2 parseStart(const std::string& text) {
  const std::string expected =
      "--start: expected X,Y,THETA (metres, radians or e.g. 90deg), got '" + text + "'";
  const auto parts = split(text, ',');
  if (parts.size() != 3) throw InputError(expected);
  Pose2 p;
  std::string th = trim(parts[2]);
  double scale = 1.0;
  if (th.size() > 3 && th.substr(th.size() - 3) == "deg") {
    th = th.substr(0, th.size() - 3);
    scale = std::numbers::pi / 180.0;
  }
  if (!parseDouble(parts[0], p.x) || !parseDouble(parts[1], p.y) || !parseDouble(th, p.theta)) {
    throw InputError(expected);
  }
  p.theta = wrapAngle(p.theta * scale);
  return p;
}

std::vector<Vec2> parsePolyline(const std::string& body, const std::string& spec) {
  std::vector<Vec2> pts;
  const auto items = split(body, ';');
  for (std::size_t i = 0; i < items.size(); ++i) {
    const auto xy = split(items[i], ',');
    Vec2 v;
    if (xy.size() != 2 || !parseDouble(xy[0], v.x) || !parseDouble(xy[1], v.y)) {
      throw InputError("--path '" + spec + "': point " + std::to_string(i + 1) + " is '" +
                       items[i] + "', expected x,y (points separated by ';')");
    }
    pts.push_back(v);
  }
  return pts;
}

std::vector<Vec2> readCsvPoints(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open the path file");
  std::vector<Vec2> pts;
  std::string line;
  int lineno = 0;
  bool first = true;
  while (std::getline(in, line)) {
    ++lineno;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    line = trim(line);
    if (line.empty()) continue;
    std::replace(line.begin(), line.end(), ';', ',');
    const auto xy = split(line, ',');
    Vec2 v;
    const bool ok = xy.size() == 2 && parseDouble(xy[0], v.x) && parseDouble(xy[1], v.y);
    if (!ok && first) {  // a header line such as "x,y"
      first = false;
      continue;
    }
    first = false;
    if (!ok)
      throw InputError(file + ":" + std::to_string(lineno) + ": expected two numbers x,y, got '" +
                       line + "'");
    pts.push_back(v);
  }
  return pts;
}

double positiveNumber(const std::string& text, const std::string& spec, const char* what) {
  double v = 0.0;
  if (!parseDouble(text, v) || v <= 0.0) {
    throw InputError("--path '" + spec + "': expected " + what + " > 0 in metres, got '" + text +
                     "'");
  }
  return v;
}

ReferencePath makePath(const std::string& spec, double corner_radius_m) {
  const auto colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::string body = colon == std::string::npos ? std::string() : spec.substr(colon + 1);
  ReferencePath path;
  const double two_pi = 2.0 * std::numbers::pi;
  if (kind == "line") {
    const double len = colon == std::string::npos ? 10.0 : positiveNumber(body, spec, "a length");
    path.lineTo({0.0, 0.0}, {len, 0.0});
    return path;
  }
  if (kind == "circle" || kind == "figure8") {
    if (colon == std::string::npos)
      throw InputError("--path '" + spec + "': expected " + kind + ":R with R > 0 in metres");
    const double r = positiveNumber(body, spec, "a radius R");
    path.append({{0.0, 0.0}, 0.0, 1.0 / r, two_pi * r});
    if (kind == "figure8") path.arc(-1.0 / r, two_pi * r);
    return path;
  }
  std::vector<Vec2> pts;
  std::string where;
  if (kind == "polyline") {
    pts = parsePolyline(body, spec);
    where = "--path '" + spec + "'";
  } else if (std::filesystem::is_regular_file(spec)) {
    pts = readCsvPoints(spec);
    where = spec;
  } else {
    throw InputError("--path: unknown path '" + spec +
                     "', expected line[:LENGTH], circle:R, figure8:R, polyline:x1,y1;x2,y2;... or "
                     "an existing CSV "
                     "file of x,y points");
  }
  path = roundPolylineCorners(pts, corner_radius_m);
  if (path.empty()) throw InputError(where + ": expected at least two distinct points");
  return path;
}

struct Metrics {
  double max_lateral = 0.0, rms_lateral = 0.0, last_half_lateral = 0.0;
  double max_wheel = 0.0;
  double settle_time = -1.0;  // < 0: never settled
};

Metrics measure(const FollowRun& run, double settle_band_m) {
  Metrics m;
  double sum2 = 0.0;
  const double half = 0.5 * run.time_s;
  double last_out = -1.0;
  for (const FollowSample& s : run.samples) {
    const double e = std::abs(s.lateral_error_m);
    m.max_lateral = std::max(m.max_lateral, e);
    m.max_wheel = std::max(m.max_wheel, maxAbsWheelSpeed(s.wheels));
    sum2 += e * e;
    if (s.t_s >= half) m.last_half_lateral = std::max(m.last_half_lateral, e);
    if (e > settle_band_m) last_out = s.t_s;
  }
  if (!run.samples.empty()) {
    m.rms_lateral = std::sqrt(sum2 / static_cast<double>(run.samples.size()));
    const double after =
        last_out < 0.0 ? 0.0 : last_out + (run.time_s / static_cast<double>(run.samples.size()));
    if (after <= run.time_s) m.settle_time = after;
  }
  return m;
}

void drawFigure(const std::string& out, const std::string& spec, const ReferencePath& path,
                const FollowRun& run, const RobotConfig& robot) {
  const std::vector<Vec2> dense = path.densify(0.01);
  // Size the track panel to the data's aspect ratio (equal axes), within limits, so a long
  // line does not leave a tall empty panel.
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  auto grow = [&](double x, double y) {
    x0 = std::min(x0, x - robot.radius_m);
    x1 = std::max(x1, x + robot.radius_m);
    y0 = std::min(y0, y - robot.radius_m);
    y1 = std::max(y1, y + robot.radius_m);
  };
  for (const Vec2& p : dense) grow(p.x, p.y);
  for (const FollowSample& s : run.samples) grow(s.pose.x, s.pose.y);
  const int width = 1000, time_panel = 280, title = 34;
  const double aspect = (y1 - y0) / std::max(1e-9, x1 - x0);
  const int track_h = static_cast<int>(std::clamp(900.0 * aspect + 110.0, 330.0, 1000.0));
  const int height = title + track_h + 2 * time_panel;
  const double content = height - title;
  Figure fig(width, height);
  fig.setTitle("exsim follow  " + spec);
  Axes& track = fig.addAxes(0.0, 0.0, 1.0, track_h / content);
  track.setTitle("Path and robot trace");
  track.setXLabel("x [m]");
  track.setYLabel("y [m]");
  track.setEqualAspect(true);
  track.setLegend(LegendPosition::Best);
  std::vector<double> px, py;
  for (const Vec2& p : dense) {
    px.push_back(p.x);
    py.push_back(p.y);
  }
  track.line(px, py, {rgb8(150, 150, 150), 5.0, {}, "reference path"});
  // A few robot outlines along the way, drawn under the trace.
  const std::size_t n = run.samples.size();
  const int outlines = 8;
  for (int k = 0; k <= outlines && n > 0; ++k) {
    const FollowSample& s =
        run.samples[std::min(n - 1, static_cast<std::size_t>(k) * (n - 1) / outlines)];
    track.circle(s.pose.x, s.pose.y, robot.radius_m,
                 {paletteColor(0).withAlpha(0.08), paletteColor(0).withAlpha(0.6), 1.0});
    track.line({s.pose.x, s.pose.x + robot.radius_m * std::cos(s.pose.theta)},
               {s.pose.y, s.pose.y + robot.radius_m * std::sin(s.pose.theta)},
               {rgb8(20, 40, 90), 1.5});
  }
  std::vector<double> tx, ty, t, e, vl, vr, fx, fy, ft;
  FollowMode prev = FollowMode::Drive;
  for (const FollowSample& s : run.samples) {
    tx.push_back(s.pose.x);
    ty.push_back(s.pose.y);
    t.push_back(s.t_s);
    e.push_back(s.lateral_error_m);
    vl.push_back(s.wheels.left);
    vr.push_back(s.wheels.right);
    if (s.mode == FollowMode::TurnOnSpot && prev != FollowMode::TurnOnSpot) {
      fx.push_back(s.pose.x);
      fy.push_back(s.pose.y);
      ft.push_back(s.t_s);
    }
    prev = s.mode;
  }
  tx.push_back(run.final_pose.x);
  ty.push_back(run.final_pose.y);
  track.line(tx, ty, {paletteColor(0), 1.8, {}, "robot (axle midpoint)"});
  track.scatter({path.front().x}, {path.front().y},
                {rgb8(40, 40, 40), MarkerShape::Square, 9, true, "path start"});
  track.scatter({path.back().x}, {path.back().y},
                {rgb8(40, 40, 40), MarkerShape::Triangle, 11, true, "path end"});
  if (!fx.empty())
    track.scatter(fx, fy,
                  {paletteColor(3), MarkerShape::Cross, 12, false, "fallback (turn on the spot)"});

  Axes& lat = fig.addAxes(0.0, track_h / content, 1.0, time_panel / content);
  lat.setTitle("Lateral error (signed distance to the path, left > 0)");
  lat.setXLabel("time [s]");
  lat.setYLabel("error [m]");
  lat.hline(0.0, {rgb8(120, 120, 120), 0.8});
  for (double f : ft) lat.vline(f, {paletteColor(3).withAlpha(0.7), 1.0, {4, 3}});
  lat.line(t, e, {paletteColor(0), 1.5});

  Axes& wheels = fig.addAxes(0.0, (track_h + time_panel) / content, 1.0, time_panel / content);
  wheels.setTitle("Wheel speeds");
  wheels.setXLabel("time [s]");
  wheels.setYLabel("speed [m/s]");
  wheels.setLegend(LegendPosition::Best);
  const double vm = robot.max_wheel_speed_mps;
  wheels.hline(vm, {paletteColor(3), 1.2, {6, 4}, "+-V_m"});
  wheels.hline(-vm, {paletteColor(3), 1.2, {6, 4}});
  wheels.hline(0.0, {rgb8(120, 120, 120), 0.8});
  wheels.line(t, vl, {paletteColor(1), 1.5, {}, "left v_l"});
  wheels.line(t, vr, {paletteColor(2), 1.5, {}, "right v_r"});
  fig.save(out);
}

}  // namespace

void addFollowCommands(CLI::App& app) {
  struct Options {
    std::string path, start, out;
    std::vector<std::string> sets;
    double dt = 1.0 / 72.0;
    double time_limit = 0.0;
    double corner_radius = 0.0;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("follow",
                         "Follow a reference path with the Lyapunov controller (paper eqs. 1-11) "
                         "on an empty plane; draw the track and print metrics");
  cmd->add_option("--path", opt->path, std::string("The path: ") + kPathHelp)->required();
  cmd->add_option("--start", opt->start,
                  "Start pose X,Y,THETA [m, m, rad or e.g. 90deg], --start=-1,0,0 for a negative "
                  "X; default: the path's start");
  cmd->add_option("--set", opt->sets,
                  "KEY=VALUE for robot.* and controller.* parameters (repeatable)");
  cmd->add_option("--dt", opt->dt,
                  "Control and integration tick [s], default 1/72 (one beam period)");
  cmd->add_option("--time-limit", opt->time_limit,
                  "Simulated time limit [s]; default 2 * length / u + 30");
  cmd->add_option("--corner-radius", opt->corner_radius,
                  "Corner arc radius for polyline and CSV paths [m], at least b; default 2 b");
  cmd->add_option("--out", opt->out, "Figure file (.png, .svg or .pdf)")->required();
  cmd->add_flag("--json", opt->json, "Print the metrics as JSON");
  cmd->callback([opt]() {
    RobotConfig robot;
    ControllerConfig controller;
    ParameterList params;
    describeParameters(robot, params);
    describeParameters(controller, params);
    for (const std::string& kv : opt->sets) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0)
        throw InputError("--set: expected KEY=VALUE, got '" + kv + "'");
      setParameter(params, trim(kv.substr(0, eq)), trim(kv.substr(eq + 1)), "--set");
    }
    validateConfig(robot, controller);
    if (!(opt->dt > 0.0 && opt->dt <= 1.0)) throw InputError("--dt: expected a tick in (0, 1] s");
    if (opt->time_limit < 0.0)
      throw InputError("--time-limit: expected a time > 0 s (0 = automatic)");
    double radius = opt->corner_radius > 0.0 ? opt->corner_radius : 2.0 * robot.half_axle_m;
    if (radius < robot.half_axle_m) {
      throw InputError("--corner-radius: expected at least robot.half_axle_m = " +
                       std::to_string(robot.half_axle_m) + " m, got " + std::to_string(radius));
    }
    const std::string ext = std::filesystem::path(opt->out).extension().string();
    if (ext != ".png" && ext != ".svg" && ext != ".pdf") {
      throw InputError("--out: expected a .png, .svg or .pdf file, got '" + opt->out + "'");
    }
    const ReferencePath path = makePath(opt->path, radius);
    Pose2 start;
    if (opt->start.empty()) {
      const PathSample s0 = path.sample(0.0);
      start = {s0.position.x, s0.position.y, s0.heading};
    } else {
      start = parseStart(opt->start);
    }
    const double limit = opt->time_limit > 0.0
                             ? opt->time_limit
                             : 2.0 * path.length() / robot.cruise_speed_mps + 30.0;
    const FollowRun run = simulateFollowing(path, start, robot, controller, opt->dt, limit);
    const Metrics m = measure(run, 0.02);
    drawFigure(opt->out, opt->path, path, run, robot);

    nlohmann::json j;
    j["path"] = opt->path;
    j["path_length_m"] = path.length();
    j["start"] = {start.x, start.y, start.theta};
    j["dt_s"] = opt->dt;
    j["time_limit_s"] = limit;
    j["finished"] = run.finished;
    j["time_s"] = run.time_s;
    j["distance_m"] = run.distance_m;
    j["final_pose"] = {run.final_pose.x, run.final_pose.y, run.final_pose.theta};
    j["final_goal_distance_m"] = run.final_goal_distance_m;
    j["max_lateral_error_m"] = m.max_lateral;
    j["final_lateral_error_m"] = run.final_lateral_error_m;
    j["rms_lateral_error_m"] = m.rms_lateral;
    j["max_lateral_error_last_half_m"] = m.last_half_lateral;
    j["lateral_settle_time_s"] =
        m.settle_time >= 0.0 ? nlohmann::json(m.settle_time) : nlohmann::json(nullptr);
    j["max_wheel_speed_mps"] = m.max_wheel;
    j["max_wheel_speed_limit_mps"] = robot.max_wheel_speed_mps;
    j["fallbacks"] = run.stats.fallbacks;
    j["heading_fallbacks"] = run.stats.heading_fallbacks;
    j["lateral_fallbacks"] = run.stats.lateral_fallbacks;
    j["progress_fallbacks"] = run.stats.progress_fallbacks;
    j["drive_time_s"] = run.stats.drive_time_s;
    j["turn_time_s"] = run.stats.turn_time_s;
    j["saturated_ticks"] = run.stats.saturated_ticks;
    j["ticks"] = run.samples.size();
    nlohmann::json params_json;
    for (const Parameter& p : params) params_json[p.key] = parameterValue(p);
    j["parameters"] = params_json;
    j["out"] = opt->out;
    if (opt->json) {
      std::cout << j.dump(2) << "\n";
    } else {
      std::cout << "follow " << opt->path << ": " << (run.finished ? "finished" : "time limit")
                << " after " << run.time_s << " s, " << run.distance_m << " m driven (path "
                << path.length() << " m)\n"
                << "  lateral error: max " << m.max_lateral << " m, final "
                << run.final_lateral_error_m << " m, last half max " << m.last_half_lateral
                << " m\n"
                << "  wheels: max |v| " << m.max_wheel << " m/s (V_m " << robot.max_wheel_speed_mps
                << "), fallbacks " << run.stats.fallbacks << "\n"
                << "  figure: " << opt->out << "\n";
    }
  });
}

}  // namespace exsim::cli
