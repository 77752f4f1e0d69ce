# RFT medium file (format: plugins/contact/rft/README.md).
# Written by scripts/rft_calibrate.lua (2026-12-21 04:15 UTC) from DEM drag of the straight part, rod_drag_reduced.yaml.
# Rod: one robot segment (scenes/rod_drag*.yaml); centre 0.067 m below the surface; speed 0.1 m/s.
# Command: scincus script scripts/rft_calibrate.lua --drag straight --jobs 1 --threads 1 --name study_beads_segment
#   --medium-out media/study_beads_segment_rft.yaml (7 angles, the reduced bed, the default law).
# `plane`: the drag of a chain segment, the rod's straight part alone (its end caps' share taken out);
# `caps`: the caps' own share, for the chain's free head front and tail back. media/study_beads_rft.yaml
# is the lone rod's, caps included in one law. docs/results.md, "RFT".
format: scincus-rft-medium-1
name: study_beads_segment
description: "in-plane RFT law fitted to the DEM drag of the straight part, rod_drag_reduced.yaml by scripts/rft_calibrate.lua"
plane:
  form: maladen2009
  C_S_N_m: 58.3166
  C_F_N_m: 8.01513
  C_L_N_m: 1.246
  gamma: 3.0089
  reference_depth_m: 0.067
  fit_rms_N_m: 0.789793
  source: "DEM drag of the straight part, rod_drag_reduced.yaml; fit form of Maladen et al. (2009)"
surface:
  zeta: 0.035492
  source: "cross-calibrated: least-squares ratio of the dem drag to the 3D RFT's (generic, zeta = 1) for the same rod at the same depth, psi = 0,15,30,45,60,75,90 deg"
caps:
  psi_deg: [0, 15, 30, 45, 60, 75, 90]
  leading_f_par_N_m: [193.155, 192.439, 167.319, 144.333, 119.164, 99.8792, 74.9542]
  trailing_f_par_N_m: [-2.86476, -6.31583, -12.8239, -21.4408, -36.9133, -51.3678, -81.4385]
  f_perp_N_m: [-4.63198, 25.2031, 46.1921, 59.8429, 69.4919, 79.5044, 83.2575]
  source: "DEM drag of the lone rod's two end caps, rod_drag_reduced.yaml, per unit of one cap's length (w/2)"
measured:
  psi_deg: [0, 15, 30, 45, 60, 75, 90]
  f_par_N_m: [8.81039, 9.11194, 7.76228, 6.09169, 4.18575, 2.17662, 0.444925]
  f_perp_N_m: [0.110467, 37.2769, 53.8963, 57.4664, 63.1454, 62.6914, 61.9988]
