# The quasi-static RFT prediction alone (docs/model.md §7): the study's robot and
# gait, no medium to integrate through; the `rft_prediction` sensor solves
# the cycle at set-up and writes rft_wave_efficiency, rft_forward_speed_m_s,
# ... to the summary. One step of 1 ms is run. scripts/rft_vs_dem.lua sweeps
# it; `qs_segments` > 48 (e.g. 240) gives the smooth-body limit (the robot
# plugin stops at 48; the prediction then calibrates beta0 itself for the
# finer chain from the same A/lambda).
name: prediction_rft
params:
  frequency_hz: 0.5
  segments: 7
  qs_segments: 0          # 0: the robot's N
  A_over_lambda: 0.2
  wavelengths: 1
world:
  dt_s: 1.0e-3
  duration_s: 1.0e-3
robot:
  type: segmented
  segments: ${segments}
  motion: fixed_depth
gait:
  type: traveling_wave
  frequency_hz: ${frequency_hz}
  A_over_lambda: ${A_over_lambda}
  wavelengths: ${wavelengths}
sensors:
  rft_prediction:
    medium: media/study_beads_rft.yaml
    segments: ${qs_segments}
