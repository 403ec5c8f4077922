# The paper's experiment (Digor, Birk, Nuechter, SIMPAR 2010, section 5):
# five map kinds x 10 random starts x the four strategies, with the default robot
# (Irma3D-like) and scanner (RIEGL VZ-400: 360 deg, 1 deg, 5 s per turn).
maps: [simple, office-empty, office-cluttered, campus-roads, campus-buildings]
starts: 10
seed: 2010
strategies: [ssrg, srg, crs, cr]
# Three models of the robot from the same starts (issue 17): the paper's findings hinge on
# them. "safe" holds a driving robot whose body would enter unseen space (the default);
# "paper" drives on regardless, as the paper's simulation did, at the price of contacts;
# "short-range" is the safe robot with a 10 m scanner instead of 30 m.
variants:
  - name: safe
    set: [guard.enabled=true]
  - name: paper
    set: [guard.enabled=false]
  - name: short-range
    set: [guard.enabled=true, scanner.max_range_m=10]
