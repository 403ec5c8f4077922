scanner:
  preset: vz400
  period_s: 5  # time for one full 360 degree turn [s]
  step_rad: 0.017453292519943295  # angle between successive beams [rad] (1 deg = 0.017453292519943295)
  fov_rad: 6.283185307179586  # field of view centred on the heading [rad] (2 pi = all around, pi = 180 deg)
  min_range_m: 0  # cells whose centre is nearer than this are not marked [m]
  max_range_m: 3e+01  # beams end here if they hit nothing [m]
  start_phase_rad: 0  # angle of beam 0 relative to the heading [rad]
  divergence_rad: 0  # full-angle beam divergence [rad]; 0 = thin Bresenham beams
  exit_diameter_m: 0  # spot diameter at the exit window [m] (divergent beams)
robot:
  max_wheel_speed_mps: 1  # largest wheel speed V_m [m/s]
  half_axle_m: 0.25  # half the distance between the wheels, b [m]
  radius_m: 0.35  # radius of the robot's disc footprint [m]
  cruise_speed_mps: 0.5  # cruise speed u of the axle midpoint, at most V_m/2 [m/s]
  max_wheel_accel_mps2: 0  # bound on each wheel's acceleration, 0 = unbounded [m/s^2]
controller:
  k1: 2  # virtual-target gain: s_dot = u cos(theta) + k1 u s1 [1/m]
  k2: 2  # heading-error gain, times u [1/m]
  gamma: 1  # weight gamma of the heading term in V1, eq. 8 [1/m^2]
  theta_a: 1  # largest approach angle, in (0, pi/2) [rad]
  k_delta: 2  # approach-angle steepness: delta = -theta_a tanh(k_delta y1) [1/m]
  fallback_heading_rad: 1.7453292519943295  # turn on the spot when the heading error exceeds this [rad]
  fallback_lateral_m: 0.5  # turn on the spot when |y1| exceeds this and grew by this since the law took over [m]
  fallback_progress_window_s: 5  # turn on the spot when the target advanced less than progress_min_m in this time [s]
  fallback_progress_min_m: 0.05  # least advance of the virtual target per progress window [m]
  turn_rate_radps: 1.5  # rate of the turn on the spot [rad/s]
  align_tolerance_rad: 0.1  # the law resumes when the heading is this close to psi(s) + delta(y1) [rad]
  corner_stop_rad: 0.2  # heading jumps above this are sharp corners: stop, turn on the spot, go on [rad]
  end_slowdown_m: 0.5  # slow down over this distance before the path's end, 0 = never [m]
  end_min_speed_ratio: 0.1  # floor of the end slowdown, fraction of the cruise speed
  goal_tolerance_m: 0.02  # finished within this distance of the path's end [m]
frontier:
  require_passable: true  # a valid frontier cell has no known obstacle within the robot radius
  min_unknown_block_m: 0.35  # side B of the all-unknown square behind a valid frontier cell [m]; 0 = off
  exact_unknown_square: true  # true: a B x B all-unknown square with the cell at a corner; false: one of the 3 x 3 aligned B-blocks around it (coarser)
planning:
  start_search_radius_m: 0  # Search radius for a traversable start when the robot's cell is not traversable; 0 = 2 x robot radius [m]
  goal_region_m: 0.35  # The goal's frontier is explored once no valid frontier cell is left within this distance of the one it aimed at; 0 = that cell alone [m]
  bounded_search: true  # Skip cells too far from every frontier cell not rejected yet to hold the closest goal (same goal distance, fewer cells settled)
  cross_thin_unknown: true  # Plan across thin unknown cells (slivers between beams) with no known obstacle within the robot radius
smoothing:
  min_turn_radius_m: 0.25  # Smallest corner arc radius of the reference path (half axle) [m]
  preferred_turn_radius_m: 0.5  # Corner arc radius tried first [m]
  radius_shrink_factor: 0.8  # Factor applied to the radius on each retry, in (0, 1)
  shorten: true  # Shorten the grid path by line of sight first
planner:
  clearance_margin_m: 0.08  # Clearance added to the robot radius for the C-space [m]
guard:
  enabled: true  # Hold the robot rather than let its body enter space the scanner has not seen
  max_gap_m: 0.02  # Widest gap between beams the body may cover, in whole cells; 0 = none [m]
  release_after_s: 0  # Release a hold on unknown space after this long; 0 = 1.25 scanner revolutions [s]
sim:
  time_limit_s: 3.6e+03  # Simulated time after which a run ends 'timeout' [s]
  stuck_time_s: 1.2e+02  # A run without new knowledge or motion for this long ends 'stuck' [s]
  contact_backoff_m: 0.15  # Distance the robot backs off after a contact before following again [m]
  timeline_period_s: 1  # Period of timeline samples [s]
map:
  resolution_m: 0  # Simulation resolution, 0 = the map's own [m]
  unknown_as: occupied  # What unknown map pixels become
