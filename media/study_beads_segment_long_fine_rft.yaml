# RFT medium file (format: plugins/contact/rft/README.md).
# Written by scripts/rft_calibrate.lua (2026-12-21 09:17 UTC) from DEM drag of the straight part, rod_drag_reduced.yaml.
# Rod: one robot segment (scenes/rod_drag*.yaml); centre 0.067 m below the surface; speed 0.1 m/s; dragged 0.12 m.
# Command: scincus script scripts/rft_calibrate.lua --drag straight --set travel_m=0.12 --set length_pd=56 --values 2.5,5,7.5,10 --refit RUNS_SMALL --add-csv RUNS_LONG/rft_calibrate.csv --name study_beads_segment_long_fine --medium-out media/study_beads_segment_long_fine_rft.yaml
# (the 0.12 m drags of study_beads_segment_long_rft.yaml at 7 angles and four more at 2.5-10 deg, where the swims' segments move)
format: scincus-rft-medium-1
name: study_beads_segment_long_fine
description: "in-plane RFT law fitted to the DEM drag of the straight part, rod_drag_reduced.yaml by scripts/rft_calibrate.lua"
plane:
  form: maladen2009
  C_S_N_m: 56.1815
  C_F_N_m: 13.325
  C_L_N_m: -3.65859
  gamma: 5.10518
  reference_depth_m: 0.067
  fit_rms_N_m: 1.36196
  source: "DEM drag of the straight part, rod_drag_reduced.yaml; fit form of Maladen et al. (2009)"
surface:
  zeta: 0.0358065
  source: "cross-calibrated: least-squares ratio of the dem drag to the 3D RFT's (generic, zeta = 1) for the same rod at the same depth, psi = 0,2.5,5,7.5,10,15,30,45,60,75,90 deg"
caps:
  psi_deg: [0, 2.5, 5, 7.5, 10, 15, 30, 45, 60, 75, 90]
  leading_f_par_N_m: [210.153, 208.847, 208.739, 205.971, 202.96, 200.152, 185.888, 161.969, 136.364, 108.676, 83.5593]
  trailing_f_par_N_m: [-1.95567, -2.48497, -2.82825, -3.15311, -4.05023, -5.00367, -11.0046, -22.0748, -41.4194, -58.3651, -83.6294]
  f_perp_N_m: [-2.28214, 2.95927, 9.49135, 15.8929, 21.3623, 27.3158, 46.3492, 67.425, 79.3883, 87.6405, 90.6677]
  source: "DEM drag of the lone rod's two end caps, rod_drag_reduced.yaml, per unit of one cap's length (w/2)"
measured:
  psi_deg: [0, 2.5, 5, 7.5, 10, 15, 30, 45, 60, 75, 90]
  f_par_N_m: [9.84746, 10.3921, 10.0125, 10.4852, 10.2555, 10.1263, 8.52776, 6.70037, 4.68831, 2.36829, -0.187172]
  f_perp_N_m: [0.633838, 15.7217, 25.9549, 33.4608, 38.1544, 45.356, 57.1351, 62.9519, 67.0108, 69.4, 70.2039]
