# A rod the size of one robot segment dragged broadside through a small
# poured bed of the study's beads (about 6,000), at the study's law: the scene
# the lammps_bed tests run on both engines (`--set contacts.bed.type=dem` or
# `lammps_bed`). The rod's top is 1 cm under the surface, about 1 PD of bed
# under it and 1.8 PD beside its ends; the drag is short (2 mm), the walls are
# near: a check that two engines agree, not a drag measurement
# (scenes/rod_drag_reduced.yaml is that).
name: lammps_drag_small
params:
  speed_m_s: 0.1
  travel_m: 0.002
  pd_m: 0.00587
  fill_pd: 12
  length_pd: 24
  width_pd: 20
  top_depth_m: 0.01
  height_m: 0.054
world:
  dt_s: 1.0e-5
  duration_s: ${travel_m / speed_m_s}
robot:
  type: rod
  psi_deg: 90
  speed_m_s: ${speed_m_s}
  height_m: ${height_m}
  center_m:
    - ${0.35 * length_pd * pd_m}
    - ${0.5 * width_pd * pd_m}
    - ${fill_pd * pd_m - top_depth_m - 0.5 * height_m}
contacts:
  bed:
    type: dem
    container:
      - ${length_pd}
      - ${width_pd}
      - 0
    fill_depth: ${fill_pd}
    settle_min_s: 0.1
    law:
      type: hertz_coulomb
sensors:
  drag_force: {}
