# One of the study's particles (5.81 mm) hitting the container floor head-on,
# no gravity (docs/model.md §1: particle-wall contacts use the same law).
# summary.json gets restitution_coefficient and contact_duration_s.
name: collision_wall
params:
  speed_m_s: 0.5
  gap_m: 2.0e-5
world:
  dt_s: 1.0e-6
  duration_s: ${gap_m / speed_m_s + 0.002}
  gravity_m_s2: [0, 0, 0]
contacts:
  dem:
    law: {type: hertz_coulomb, k: 2.0e5, G_n: 5.0, mu_pp: 0.08, mu_bp: 0.27}
    units: m
    container: [0.1, 0.1, 0]
    walls: floor
    expected_speed_m_s: ${speed_m_s}
    particles:
      - {position_m: [0.05, 0.05, "${0.002905 + gap_m}"], velocity_m_s: [0, 0, "${-speed_m_s}"], diameter_m: 0.00581}
sensors:
  collision: {particle: 0, other: -1}
