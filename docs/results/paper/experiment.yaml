# The paper's experiment (Digor, Birk, Nuechter, SIMPAR 2010, section 5):
# five map kinds x 10 random starts x the four strategies, with the default robot
# (Irma3D-like) and scanner (RIEGL VZ-400: 360 deg, 1 deg, 5 s per turn).
maps: [simple, office-empty, office-cluttered, campus-roads, campus-buildings]
starts: 10
seed: 2010
strategies: [ssrg, srg, crs, cr]
