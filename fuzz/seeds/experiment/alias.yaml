maps: &m [simple]
starts: 1
seed: 0
strategies: [srg]
robot: &r {radius_m: 0.3}
