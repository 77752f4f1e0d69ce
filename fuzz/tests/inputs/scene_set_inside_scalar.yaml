#set robot.segments=5
robot: segmented
world: {dt_s: 0.001, duration_s: 1}
