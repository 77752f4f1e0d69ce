# Two of the study's particles (5.81 and 5.93 mm) meeting head-on without
# gravity (docs/model.md §1); summary.json gets restitution_coefficient and
# contact_duration_s. Approach speed: --set speed_m_s=...
name: collision_pair
params:
  speed_m_s: 0.5
  gap_m: 2.0e-5      # initial surface gap
world:
  dt_s: 1.0e-6
  duration_s: ${gap_m / speed_m_s + 0.0015}
  gravity_m_s2: [0, 0, 0]
contacts:
  dem:
    law: {type: hertz_coulomb, k: 2.0e5, G_n: 5.0, mu_pp: 0.08, mu_bp: 0.27}
    units: m
    container: [0.1, 0.1, 0]
    walls: none
    expected_speed_m_s: ${speed_m_s}
    particles:
      - {position_m: [0.04, 0.05, 0.05], velocity_m_s: ["${0.5*speed_m_s}", 0, 0], diameter_m: 0.00581}
      - {position_m: ["${0.04 + 0.00587 + gap_m}", 0.05, 0.05], velocity_m_s: ["${-0.5*speed_m_s}", 0, 0], diameter_m: 0.00593}
sensors:
  collision: {particle: 0, other: 1}
