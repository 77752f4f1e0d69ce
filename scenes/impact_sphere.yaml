# The study's impact test (docs/model.md §2): the 6.35 cm, 385 g aluminium sphere
# hits a poured, levelled bed at impact_speed_m_s; an accelerometer records
# its acceleration in g; summary.json gets peak_acceleration_g and
# penetration_depth_m.
# The default bed has the study's depth (24 PD: at 3 m/s, the top of the
# study's 0.5-3 m/s range, a 16 PD bed let the sphere press a bead through
# the floor) on a reduced footprint (32 x 32 PD, ~29k particles); the study's
# bed is 188 x 62 PD filled 24 PD deep:
#   scincus run scenes/impact_sphere.yaml --set bed_length_pd=188 \
#     --set bed_width_pd=62                          (see scripts/impact_sweep.sh)
# The bed is prepared once and then loaded from the bed cache.
name: impact_sphere
params:
  impact_speed_m_s: 1.4
  bed_length_pd: 32
  bed_width_pd: 32
  fill_pd: 24
  pd_m: 0.00587       # mean particle diameter of the 50:50 5.81/5.93 mm mix
  duration_s: 0.05
world:
  dt_s: 5.0e-6        # contact of the smallest pair at 3 m/s lasts 3.9e-4 s: 1/50 is 7.7e-6 s
  duration_s: ${duration_s}
robot:
  type: sphere_intruder
  diameter_m: 0.0635
  mass_kg: 0.385
  position_m: ["${0.5*bed_length_pd*pd_m}", "${0.5*bed_width_pd*pd_m}", 0]
  surface_z_m: ${fill_pd*pd_m}
  impact_speed_m_s: ${impact_speed_m_s}
  gap_m: 0.001
contacts:
  dem:
    law: {type: hertz_coulomb, k: 2.0e5, G_n: 5.0, mu_pp: 0.08, mu_bp: 0.27}
    units: pd
    container: ["${bed_length_pd}", "${bed_width_pd}", 0]
    fill_depth: ${fill_pd}
    diameters_m: [0.00581, 0.00593]
    fractions: [0.5, 0.5]
    density_kg_m3: 1060
    expected_speed_m_s: ${max(impact_speed_m_s, 0.5)}
sensors:
  accelerometer: {rate_hz: 20000}
