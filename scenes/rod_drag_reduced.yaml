# Drag experiment of docs/model.md §7: a rod the size of one robot segment
# (0.48/7 m straight part, 0.028 m wide with half-disc ends, 0.054 m tall)
# dragged at constant speed through a poured bed of the study's beads
# (docs/model.md §1) at the robot's subsurface depth (its top 4 cm below the
# levelled surface), its axis at psi_deg to the velocity. The summary gets the
# drag along and across the velocity (drag_along_N, drag_across_N) and per
# unit length along and across the rod's axis (drag_par_N_m, drag_perp_N_m),
# averaged over the second half of the drag. scripts/rft_calibrate.lua sweeps
# psi_deg and fits the in-plane RFT law.
#
# REDUCED for quick checks: a 40 x 34 x 24 PD bed (the study's depth) and half
# the drag distance of scenes/rod_drag.yaml. Sized against wall effects so that at any
# psi the rod stays at least 8 PD from every wall over the whole drag: 8 PD of
# bed under it, 8.8 PD beside it broadside, its back end 8.8 PD from the
# back wall at psi 0 (start_x_m 0.1), its front 9.6 PD from the front wall at
# the end. The dem plugin warns before the run when a longer drag
# (travel_m) would come closer.
name: rod_drag_reduced
params:
  psi_deg: 90
  speed_m_s: 0.1        # quasi-static: Froude number v^2/(g w) ~ 0.04
  travel_m: 0.03        # drag distance (half a rod length: reduced)
  pd_m: 0.00587         # mean particle diameter
  fill_pd: 24           # bed depth (the study's: 8 PD under the rod)
  length_pd: 40
  width_pd: 34
  top_depth_m: 0.04     # rod top below the surface (the study's burial depth)
  height_m: 0.054
  start_x_m: 0.1
  density_kg_m3: 1060
  mu_pp: 0.08
  mu_bp: 0.27
world:
  dt_s: 1.0e-5          # the DEM law asks for <= 1.1e-5 s (hertz_coulomb, 50 steps per contact)
  duration_s: ${travel_m / speed_m_s}
robot:
  type: rod
  psi_deg: ${psi_deg}
  speed_m_s: ${speed_m_s}
  height_m: ${height_m}
  center_m:
    - ${start_x_m}
    - ${0.5 * width_pd * pd_m}
    - ${fill_pd * pd_m - top_depth_m - 0.5 * height_m}
contacts:
  dem:
    container:
      - ${length_pd}
      - ${width_pd}
      - 0
    fill_depth: ${fill_pd}
    density_kg_m3: ${density_kg_m3}
    expected_speed_m_s: 0.5
    law:
      type: hertz_coulomb
      mu_pp: ${mu_pp}
      mu_bp: ${mu_bp}
sensors:
  drag_force:
    average_from_s: ${0.5 * travel_m / speed_m_s}
