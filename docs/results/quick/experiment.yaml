# A small experiment for a quick look (a few minutes on 2 cores): two of the paper's map
# kinds, two random starts, the four strategies.
maps: [simple, office-cluttered]
starts: 2
seed: 2010
strategies: [ssrg, srg, crs, cr]
