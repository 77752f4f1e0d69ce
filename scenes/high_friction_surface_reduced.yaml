# Reduced variant of high_friction_surface.yaml for tests and demos: the same robot and gait
# in a 1.75 x 0.42 m container filled 0.14 m deep with beads twice as coarse
# (11.62/11.86 mm, 11.74 mm mean: PD below; the same law and densities), dt 2e-5 s.
# Sized against wall effects so that the default run (one start-up and two measured
# cycles at 1 Hz) keeps every segment at least 8 PD from every wall, even at
# no slip: the dem plugin's pre-run check takes the travel at the wave speed
# f * lambda (0.36 m/s at 1 Hz) for the 3 s of the gait, 1.08 m, and the wave's
# lateral reach (0.087 m about the body's line); the robot's tail starts 9 PD
# from the back wall.
# The travel at no slip is one wavelength per cycle at any frequency: with
# more cycles the check warns before the run (enlarge with --set bed_length_m=...).
name: high_friction_surface_reduced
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
  fill_m: 0.14
  bed_length_m: 1.75
  bed_width_m: 0.42
  start_x_m: 0.36        # robot centre: its tail 0.106 m (9 PD) from the back wall
world:
  dt_s: 2.0e-5
  duration_s: "${relax_s + cycles / frequency_hz}"
robot:
  type: segmented
  segments: "${segments}"
  motion: free_heave
  center_m: ["${start_x_m}", "${bed_width_m / 2}", "${fill_m + gap_m + 0.027}"]
gait:
  type: traveling_wave
  frequency_hz: "${frequency_hz}"
  A_over_lambda: "${A_over_lambda}"
  start_s: "${relax_s}"
contacts:
  dem:
    law: {type: hertz_coulomb, k: 2.0e5, G_n: 5.0, mu_pp: "${mu_pp}", mu_bp: "${mu_bp}"}
    units: m
    container: ["${bed_length_m}", "${bed_width_m}", 0]
    fill_depth: "${fill_m}"
    diameters_m: [0.01162, 0.01186]
    density_kg_m3: "${density_kg_m3}"
sensors:
  com_tracker: {rate_hz: 100}
  markers: {rate_hz: 100}
  joint_torque: {rate_hz: 200}
  swim_summary: {rate_hz: 200}
  segment_forces: {rate_hz: 100}
