? [robot, radius_m]
: 0.3
robot: {? {a: 1} : 2}
