# Subsurface swimming (docs/model.md §6.1): the study's seven-segment robot buried
# with its top 4 cm below the levelled surface of the study's bed
# (188 x 62 PD, filled 24 PD deep, 5.81/5.93 mm beads, about 300k particles),
# A/lambda = 0.2, xi = 1. The bed relaxes around the robot for relax_s, then
# the wave ramps in over one cycle; the swim summary uses the cycles after it.
name: subsurface_swim
params:
  frequency_hz: 1.0
  A_over_lambda: 0.2
  segments: 7
  mu_pp: 0.08
  mu_bp: 0.27
  density_kg_m3: 1060
  depth_m: 0.04          # robot top below the levelled surface
  cycles: 3              # the start-up cycle included
  relax_s: 0.05
  pd_m: 0.00587          # mean particle diameter
  fill_pd: 24
  # The study's container and start. At this model's speed (0.23 m/s) one start-up and two
  # measured cycles carry the nose into the front wall (the pre-run check warns); for two
  # measured cycles clear of the walls: --set length_pd=220 --set start_x_m=0.30 (docs/results.md).
  length_pd: 188
  width_pd: 62
  start_x_m: 0.45        # robot centre
world:
  dt_s: 1.0e-5
  duration_s: "${relax_s + cycles / frequency_hz}"
robot:
  type: segmented
  segments: "${segments}"
  motion: fixed_depth
  center_m: ["${start_x_m}", "${0.5 * width_pd * pd_m}", "${fill_pd * pd_m - depth_m - 0.027}"]
gait:
  type: traveling_wave
  frequency_hz: "${frequency_hz}"
  A_over_lambda: "${A_over_lambda}"
  start_s: "${relax_s}"
contacts:
  dem:
    law: {type: hertz_coulomb, k: 2.0e5, G_n: 5.0, mu_pp: "${mu_pp}", mu_bp: "${mu_bp}"}
    units: pd
    container: ["${length_pd}", "${width_pd}", 0]
    fill_depth: "${fill_pd}"
    density_kg_m3: "${density_kg_m3}"
sensors:
  com_tracker: {rate_hz: 100}
  markers: {rate_hz: 100}
  joint_torque: {rate_hz: 200}
  swim_summary: {rate_hz: 200}
  segment_forces: {rate_hz: 100}
