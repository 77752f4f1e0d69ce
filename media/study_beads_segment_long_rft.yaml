# RFT medium file (format: plugins/contact/rft/README.md).
# Written by scripts/rft_calibrate.lua (2026-12-21 08:35 UTC) from DEM drag of the straight part, rod_drag_reduced.yaml.
# Rod: one robot segment (scenes/rod_drag*.yaml); centre 0.067 m below the surface; speed 0.1 m/s; dragged 0.12 m.
# Command: scincus script scripts/rft_calibrate.lua --drag straight --jobs 2 --threads 1 --set travel_m=0.12 --set length_pd=56 --name study_beads_segment_long --medium-out media/study_beads_segment_long_rft.yaml
# (each drag 0.12 m, four times the reduced scene's 0.03 m, averaged over its second half, in a 56 PD long bed)
format: scincus-rft-medium-1
name: study_beads_segment_long
description: "in-plane RFT law fitted to the DEM drag of the straight part, rod_drag_reduced.yaml by scripts/rft_calibrate.lua"
plane:
  form: maladen2009
  C_S_N_m: 60.6715
  C_F_N_m: 10.5914
  C_L_N_m: -0.771211
  gamma: 3.66909
  reference_depth_m: 0.067
  fit_rms_N_m: 0.719529
  source: "DEM drag of the straight part, rod_drag_reduced.yaml; fit form of Maladen et al. (2009)"
surface:
  zeta: 0.0390883
  source: "cross-calibrated: least-squares ratio of the dem drag to the 3D RFT's (generic, zeta = 1) for the same rod at the same depth, psi = 0,15,30,45,60,75,90 deg"
caps:
  psi_deg: [0, 15, 30, 45, 60, 75, 90]
  leading_f_par_N_m: [210.153, 200.152, 185.888, 161.969, 136.364, 108.676, 83.5593]
  trailing_f_par_N_m: [-1.95567, -5.00367, -11.0046, -22.0748, -41.4194, -58.3651, -83.6294]
  f_perp_N_m: [-2.28214, 27.3158, 46.3492, 67.425, 79.3883, 87.6405, 90.6677]
  source: "DEM drag of the lone rod's two end caps, rod_drag_reduced.yaml, per unit of one cap's length (w/2)"
measured:
  psi_deg: [0, 15, 30, 45, 60, 75, 90]
  f_par_N_m: [9.84746, 10.1263, 8.52776, 6.70037, 4.68831, 2.36829, -0.187172]
  f_perp_N_m: [0.633838, 45.356, 57.1351, 62.9519, 67.0108, 69.4, 70.2039]
