# A short surface swim on a small bed of the study's beads (about 8,500): a
# 16 cm five-segment robot laid on the surface, one and a half gait cycles
# at 2 Hz after 0.03 s of settling. The lammps_bed tests run it on both engines
# (`--set contacts.bed.type=dem` or `lammps_bed`) and compare the centre of
# mass's travel; the bed is shallow and the walls near: a check that two
# engines agree, not a swim result (scenes/surface_swim_reduced.yaml is one).
name: lammps_swim_small
params:
  frequency_hz: 2.0
  relax_s: 0.03
  cycles: 1.5
  fill_m: 0.03
  bed_length_m: 0.4
  bed_width_m: 0.12
world:
  dt_s: 1.0e-5
  duration_s: ${relax_s + cycles / frequency_hz}
robot:
  type: segmented
  segments: 5
  length_m: 0.16
  width_m: 0.016
  height_m: 0.02
  mass_kg: 0.1
  motion: free_heave
  center_m: [0.12, 0.06, "${fill_m + 0.0005 + 0.01}"]
gait:
  type: traveling_wave
  frequency_hz: ${frequency_hz}
  A_over_lambda: 0.2
  start_s: ${relax_s}
contacts:
  bed:
    type: dem
    units: m
    container: ["${bed_length_m}", "${bed_width_m}", 0]
    fill_depth: ${fill_m}
    settle_min_s: 0.1
    slip_velocity: full_radius
    law: {type: hertz_coulomb}
sensors:
  com_tracker: {rate_hz: 1000}
