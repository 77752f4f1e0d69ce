# Subsurface swimming (docs/model.md §6.1) in the RFT medium instead of the DEM
# bed: the study's 7-segment robot held at its burial depth (top 4 cm below
# the surface, fixed_depth), A/lambda = 0.2, xi = 1, in the in-plane RFT law
# of the study's beads (media/study_beads_rft.yaml, calibrated from the DEM
# rod drag by scripts/rft_calibrate.lua). The `rft_prediction` sensor adds
# the quasi-static prediction (rft_wave_efficiency) beside the dynamic one
# (wave_efficiency): with the robot's inertia negligible against granular
# drag the two agree.
#
# Time step: the plugin integrates each segment's RFT force linearly
# implicitly (`integration: implicit`), so the stiff rate-independent law is
# stable at 1e-4 s; with `integration: explicit` the step must stay below
# m v_reg / F per segment (~1e-5 s here; a coarser one is refused).
name: subsurface_swim_rft
params:
  frequency_hz: 0.5
  cycles: 3
  segments: 7
  A_over_lambda: 0.2
  surface_z_m: 0.14088     # 24 PD of 5.87 mm, the study's bed
  top_depth_m: 0.04
  height_m: 0.054
  regularization_m_s: 0.005
  dt_s: 1.0e-4
world:
  dt_s: ${dt_s}
  duration_s: ${cycles / frequency_hz}
robot:
  type: segmented
  segments: ${segments}
  motion: fixed_depth
  height_m: ${height_m}
  center_m:
    - 0
    - 0
    - ${surface_z_m - top_depth_m - 0.5 * height_m}
gait:
  type: traveling_wave
  frequency_hz: ${frequency_hz}
  A_over_lambda: ${A_over_lambda}
contacts:
  rft:
    medium: media/study_beads_rft.yaml   # the prediction below must use the same file
    law: plane
    surface_z_m: ${surface_z_m}
    regularization_m_s: ${regularization_m_s}
sensors:
  com_tracker: {rate_hz: 100}
  joint_torque: {rate_hz: 100}
  swim_summary: {rate_hz: 200}
  segment_forces: {rate_hz: 100}
  rft_prediction:
    medium: media/study_beads_rft.yaml
