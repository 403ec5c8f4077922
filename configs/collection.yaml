# A map collection (README, "Map collections and sharded benches"): the HouseExpo-format floor
# plans shipped in maps/houseexpo and a generated family of six simple maps, one start each,
# the four strategies. At 5 cm a run takes about a second; the whole file a minute on 2 cores.
maps:
  - {files: "../maps/houseexpo/*.json"}
  - {generate: simple, seeds: [1, 6]}
starts: 1
seed: 18
strategies: [ssrg, srg, crs, cr]
map:
  resolution_m: 0.05
