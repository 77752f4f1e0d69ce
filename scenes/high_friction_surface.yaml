# Surface swimming in the poppy-seed-like high-friction medium (docs/model.md §1,
# §6.8: mu_pp = 0.46, mu_bp = 0.55, the same 6 mm beads): the study's robot laid
# on the levelled surface of the study's bed, free to sink or rise (free_heave), A/lambda =
# 0.2, xi = 1. It settles onto the bed for relax_s, then the wave ramps in over
# one cycle; the swim summary uses the cycles after it (mean_lift_N: the
# vertical force of the bed on the body).
name: high_friction_surface
params:
  frequency_hz: 1.0
  A_over_lambda: 0.2
  segments: 7
  mu_pp: 0.46
  mu_bp: 0.55
  density_kg_m3: 1060
  gap_m: 0.001           # robot bottom above the levelled surface at the start
  cycles: 3              # the start-up cycle included
  relax_s: 0.1
  pd_m: 0.00587          # mean particle diameter
  fill_pd: 24
world:
  dt_s: 1.0e-5
  duration_s: "${relax_s + cycles / frequency_hz}"
robot:
  type: segmented
  segments: "${segments}"
  motion: free_heave
  center_m: [0.45, "${31 * pd_m}", "${fill_pd * pd_m + gap_m + 0.027}"]
gait:
  type: traveling_wave
  frequency_hz: "${frequency_hz}"
  A_over_lambda: "${A_over_lambda}"
  start_s: "${relax_s}"
contacts:
  dem:
    law: {type: hertz_coulomb, k: 2.0e5, G_n: 5.0, mu_pp: "${mu_pp}", mu_bp: "${mu_bp}"}
    units: pd
    container: [188, 62, 0]
    fill_depth: "${fill_pd}"
    density_kg_m3: "${density_kg_m3}"
sensors:
  com_tracker: {rate_hz: 100}
  markers: {rate_hz: 100}
  joint_torque: {rate_hz: 200}
  swim_summary: {rate_hz: 200}
  segment_forces: {rate_hz: 100}
