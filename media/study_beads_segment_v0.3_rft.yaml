# RFT medium file (format: plugins/contact/rft/README.md).
# Written by scripts/rft_calibrate.lua (2026-12-21 04:42 UTC) from DEM drag of the straight part, rod_drag_reduced.yaml.
# Rod: one robot segment (scenes/rod_drag*.yaml); centre 0.067 m below the surface; speed 0.3 m/s.
# Command: scincus script scripts/rft_calibrate.lua --drag straight --jobs 1 --threads 1 --set speed_m_s=0.3
#   --name study_beads_segment_v0.3 --medium-out media/study_beads_segment_v0.3_rft.yaml
# media/study_beads_segment_rft.yaml at three times the drag speed (the swim's elements move at
# 0.1-0.4 m/s): how much the RFT depends on the speed its rate-independent law was measured at.
format: scincus-rft-medium-1
name: study_beads_segment_v0.3
description: "in-plane RFT law fitted to the DEM drag of the straight part, rod_drag_reduced.yaml by scripts/rft_calibrate.lua"
plane:
  form: maladen2009
  C_S_N_m: 64.3426
  C_F_N_m: 13.0209
  C_L_N_m: -5.5317
  gamma: 2.85306
  reference_depth_m: 0.067
  fit_rms_N_m: 1.33509
  source: "DEM drag of the straight part, rod_drag_reduced.yaml; fit form of Maladen et al. (2009)"
surface:
  zeta: 0.0408383
  source: "cross-calibrated: least-squares ratio of the dem drag to the 3D RFT's (generic, zeta = 1) for the same rod at the same depth, psi = 0,15,30,45,60,75,90 deg"
caps:
  psi_deg: [0, 15, 30, 45, 60, 75, 90]
  leading_f_par_N_m: [207.788, 207.679, 185.957, 160.174, 137.818, 97.3336, 73.3799]
  trailing_f_par_N_m: [-0.410317, -2.36959, -6.9164, -16.0018, -36.1271, -47.2112, -84.0448]
  f_perp_N_m: [-0.85427, 26.9488, 52.4803, 68.336, 77.034, 86.202, 89.8778]
  source: "DEM drag of the lone rod's two end caps, rod_drag_reduced.yaml, per unit of one cap's length (w/2)"
measured:
  psi_deg: [0, 15, 30, 45, 60, 75, 90]
  f_par_N_m: [7.59545, 9.13653, 7.84423, 7.09847, 4.97263, 2.82984, -0.273195]
  f_perp_N_m: [-0.271446, 43.803, 55.5801, 66.0359, 71.2118, 73.2632, 75.7775]
