# RFT medium file (format: plugins/contact/rft/README.md).
# Written by scripts/rft_calibrate.lua (2026-12-15 18:54 UTC) from DEM drag of the straight part, rod_drag_reduced.yaml.
# The drag of a chain segment: the rod's straight part alone (--drag straight), its end caps' share
# taken out; media/study_beads_rft.yaml is the lone rod's (caps included). docs/results.md, "RFT".
# Rod: one robot segment (scenes/rod_drag*.yaml); centre 0.067 m below the surface; speed 0.1 m/s.
format: scincus-rft-medium-1
name: study_beads_segment
description: "in-plane RFT law fitted to the DEM drag of the straight part, rod_drag_reduced.yaml by scripts/rft_calibrate.lua"
plane:
  form: maladen2009
  C_S_N_m: 58.1686
  C_F_N_m: 10.2091
  C_L_N_m: -1.9741
  gamma: 2.89647
  reference_depth_m: 0.067
  fit_rms_N_m: 0.767364
  source: "DEM drag of the straight part, rod_drag_reduced.yaml; fit form of Maladen et al. (2009)"
surface:
  zeta: 0.0363499
  source: "cross-calibrated: least-squares ratio of the dem drag to the 3D RFT's (generic, zeta = 1) for the same rod at the same depth, psi = 0,15,30,45,60,75,90 deg"
measured:
  psi_deg: [0, 15, 30, 45, 60, 75, 90]
  f_par_N_m: [8.31921, 8.73718, 7.28799, 6.54801, 4.71044, 2.34752, 0.0647187]
  f_perp_N_m: [-0.1761, 38.1881, 52.1801, 58.7829, 61.873, 66.8807, 64.8863]
