name: seed
maps: [simple, office-empty]
starts: 3
seed: 42
strategies: [ssrg, cr]
robot:
  radius_m: 0.3
sim: {time_limit_s: 600}
set: [guard.enabled=false, scanner.preset=lms200]
