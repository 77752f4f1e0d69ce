# The study's robot on a flat plastic sheet covered with cloth (docs/model.md §6.7):
# isotropic Coulomb friction 0.3, f = 0.5 Hz, 5 cycles.
name: rigid_floor_isotropic
params:
  frequency_hz: 0.5
  cycles: 5
  friction: 0.3
  segments: 7
  A_over_lambda: 0.2
world:
  dt_s: 1.0e-3
  duration_s: ${cycles / frequency_hz}
robot:
  type: segmented
  segments: ${segments}
  motion: free_heave
  center_m: [0, 0, 0.027]
gait:
  type: traveling_wave
  frequency_hz: ${frequency_hz}
  A_over_lambda: ${A_over_lambda}
contacts:
  rigid_floor:
    friction: ${friction}
sensors:
  com_tracker: {rate_hz: 100}
  markers: {rate_hz: 100}
  joint_torque: {rate_hz: 100}
  swim_summary: {rate_hz: 200}
