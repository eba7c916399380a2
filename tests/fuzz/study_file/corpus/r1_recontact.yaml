name: r1_recontact
description: R1 heading, Hs, Tp and hoisting speed against re-contacts, impact velocity and clearance after lift-off
# Seed 000 section 3 ("lifting off"): whether the barge and the jacket hit again after lift-off
# at several hoisting speeds in several seas. The study gives no figures for it: there are no
# published figures to compare.
scene: r1_lift_off
axes:
  - name: heading
    key: environment.waves.heading_deg
    values: [90, 180]
  - name: hs
    key: environment.waves.hs
    values: [1.0, 2.0]
  - name: tp
    key: environment.waves.tp
    values: [6, 8]
  - name: hoist_m_s
    values: [0.1, 0.2, 0.4]
derived:
  # the winch pays in: a negative speed
  - {key: operation.hoist.speed, value: -hoist_m_s}
collect:
  lift_off_s: contacts.jacket.barge.lift_off_s
  recontacts: contacts.jacket.barge.recontacts
  impact_velocity_m_s: contacts.jacket.barge.recontact_max_impact_velocity_m_per_s
  recontact_force_N: contacts.jacket.barge.recontact_max_force_N
  min_clearance_m: contacts.jacket.barge.min_clearance_after_lift_off_m
  max_tension_N: lifting_gear.main_wire.max_tension_N
tables:
  - {name: recontacts, metrics: [recontacts], rows: hoist_m_s, columns: hs, statistic: max}
  - {name: clearance, metrics: [min_clearance_m], rows: hoist_m_s, columns: heading, statistic: min}
plots:
  - {metric: recontacts, x: hoist_m_s, lines: hs, statistic: max}
  - {metric: impact_velocity_m_s, x: hoist_m_s, lines: hs, statistic: max}
