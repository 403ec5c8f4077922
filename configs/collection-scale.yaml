# The scale check of sharded benches (README, "Map collections and sharded benches";
# docs/results/collection-scale.md): 204 generated maps of the five kinds, one start, the four
# strategies, all at 5 cm so that the cost per explored square metre can be compared across
# map sizes (80 m^2 simple to 15 000 m^2 campus). 816 runs; about 4 CPU-minutes.
maps:
  - {generate: simple, seeds: [1, 60]}
  - {generate: office-empty, seeds: [1, 60]}
  - {generate: office-cluttered, seeds: [1, 60]}
  - {generate: campus-roads, seeds: [1, 12]}
  - {generate: campus-buildings, seeds: [1, 12]}
starts: 1
seed: 2026
strategies: [ssrg, srg, crs, cr]
map:
  resolution_m: 0.05
