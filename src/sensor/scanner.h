#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "grid/cell.h"
#include "grid/grid.h"
#include "grid/parameter.h"

namespace exsim {

/// A continuously rotating scanner. Beam k leaves at t_k = k / beamRate() at world angle
/// robot_heading(t_k) + start_phase + k * step, and fires only while that angle, relative to
/// the robot, lies inside the field of view.
struct ScannerConfig {
  /// Preset this was made from ("vz400", "lms200").
  std::string preset = "vz400";
  /// Time for one full 360 degree turn. [Limit: > 0] [Units: s]
  double period_s = 5.0;
  /// Angle between successive beams. [Limit: > 0] [Units: rad]
  double step_rad = 3.14159265358979323846 / 180.0;
  /// Field of view centred on the robot's heading; 2 pi = all around. [Limit: (0, 2 pi]] [Units:
  /// rad]
  double fov_rad = 2.0 * 3.14159265358979323846;
  /// Cells nearer than this are not marked. [Limit: >= 0] [Units: m]
  double min_range_m = 0.0;
  /// Beams end here if they hit nothing. [Limit: > min_range_m] [Units: m]
  double max_range_m = 30.0;
  /// Angle of beam 0 relative to the robot's heading. [Units: rad]
  double start_phase_rad = 0.0;
  /// Full-angle beam divergence; 0 = thin Bresenham beams. [Limit: >= 0] [Units: rad]
  double divergence_rad = 0.0;
  /// Spot diameter at the exit window (for divergent beams). [Limit: >= 0] [Units: m]
  double exit_diameter_m = 0.0;

  /// Beams per second: (2 pi / step) / period.
  double beamRate() const;
};

/// The preset called 'name'; throws InputError for an unknown name.
/// "vz400": the paper's RIEGL VZ-400: 360 deg, 1 deg, 5 s (72 beams/s), 30 m, thin beams.
/// "lms200": a SICK LMS-200-like 2D scanner: 180 deg field of view centred on the heading,
/// 1 deg, divergence 0.0079 rad + 0.5 mm exit (4.0 cm spot at 5 m), 30 m, period 2.5 s: 144
/// beam slots/s of which the 181 in the field fire (72 beams/s on average, the VZ-400's
/// measurement budget), a full front sweep every 2.5 s starting at -90 deg.
ScannerConfig scannerPreset(const std::string& name);
/// The names scannerPreset accepts.
std::vector<std::string> scannerPresetNames();
/// Adds "scanner.*" parameters for 'config' to 'out'. Angles are set in radians
/// (scanner.step_rad, scanner.fov_rad, scanner.start_phase_rad), like the fields they set.
void describeParameters(ScannerConfig& config, ParameterList& out);
/// Throws InputError naming the "scanner.*" key if 'config' breaks a documented limit.
void validateScannerConfig(const ScannerConfig& config);

/// The cells one beam touched: free cells in order from the robot, then the hit (if any).
struct BeamTrace {
  /// Cells that become known free, in order of distance (flat indices).
  std::vector<std::uint32_t> free_cells;
  /// Cells that become known occupied (one for a thin beam; a footprint for a divergent one).
  std::vector<std::uint32_t> occupied_cells;
  /// End point of the beam (hit point or max range). [Units: m]
  Vec2 end;
  /// True if the beam hit an obstacle before max range.
  bool hit = false;
  /// Empties the cell lists and clears 'hit'.
  void clear() {
    free_cells.clear();
    occupied_cells.clear();
    hit = false;
  }
};

/// Traces one thin beam with integer Bresenham from the cell of 'origin' at world 'angle' to
/// the cell holding origin + max_range * direction: cells before the first truth-occupied cell
/// are free (the robot's own cell first), that cell occupied, else free to max range; cells
/// outside the grid end the beam. Cells whose centre is nearer than min_range_m are not
/// marked (an obstacle there still stops the beam, unmeasured).
void traceBeam(const TruthMap& truth, Vec2 origin, double angle, const ScannerConfig& config,
               BeamTrace& out);

/// Traces a beam with divergence: marks every cell its widening footprint covers (the paper's
/// "altered Bresenham"); equals traceBeam when divergence and exit diameter are 0. Model: the
/// central Bresenham line plus parallel lanes one cell apart along the minor axis; at range d
/// the footprint is exit_diameter + d * divergence wide and a lane fires where its cell
/// overlaps it; each lane stops at its own first obstacle and a lane that opens outside a
/// blocked one starts blocked (shadows widen). 'hit' and 'end' report the nearest hit.
void traceDivergentBeam(const TruthMap& truth, Vec2 origin, double angle,
                        const ScannerConfig& config, BeamTrace& out);

/// Keeps the beam counter and answers which beam fires when.
class RotatingScanner {
 public:
  /// Throws InputError (via validateScannerConfig) for a config outside its limits.
  explicit RotatingScanner(const ScannerConfig& config);
  /// The config it fires with.
  const ScannerConfig& config() const { return config_; }
  /// Time between beams. [Units: s]
  double beamPeriod() const { return 1.0 / config_.beamRate(); }
  /// Time at which beam 'k' leaves: k / beamRate(). [Units: s]
  double beamTime(std::int64_t k) const;
  /// Angle of beam 'k' relative to the robot's heading, wrapped to (-pi, pi].
  double beamAngle(std::int64_t k) const;
  /// True if beam 'k' lies inside the field of view.
  bool fires(std::int64_t k) const;
  /// Beams per full revolution.
  int beamsPerRevolution() const;
  /// Fires beam 'k' from 'pose' into 'truth'; returns false (and leaves 'out' empty) if
  /// the beam lies outside the field of view.
  bool fire(std::int64_t k, const TruthMap& truth, const Pose2& pose, BeamTrace& out) const;

 private:
  ScannerConfig config_;
};

}  // namespace exsim
