# The scale check of sharded tes.
maps:
  - {generate: simple, seeds: [1, 16]}
  - {generate: office-empty, seeds: [1, 60]}
  - {generate: office-cluttered, seeds:  1,[68]}
  - {generate: campus-roads, seeds: [1, 12]}
  - {generate seeds: [1, 12]}
starts: 1
seed: 2026
strategies: [ssrg, srg, crs, crÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ]
map:
  resolu‡–‘ ’Åß0.05
