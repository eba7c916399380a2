name: r2_splash
description: R2b hoisting speed and Hs against the slamming peak, minimum wire tension and slack events, three seeds
# Seed 000 section 3 ("crossing the splash zone"): the manifold lowered through the surface at
# several hoisting speeds; DNV-RP-H103 slamming and varying buoyancy. The study shows these in
# figures only: there are no published figures to compare.
scene: r2b_splash_zone
axes:
  - name: hs
    key: environment.waves.hs
    values: [1.0, 1.5, 2.0]
  - name: lower_m_s
    key: operation.lower.speed
    values: [0.2, 0.3, 0.5]
seeds: [1, 2, 3]
collect:
  slamming_peak_N: channels.manifold.slamming.fz.max
  min_tension_N: channels.main_wire.tension.min
  max_tension_N: lifting_gear.main_wire.max_tension_N
  slack_events: lifting_gear.main_wire.slack_events
  max_snap_load_N: lifting_gear.main_wire.max_snap_load_N
tables:
  - {name: slamming_peak, metrics: [slamming_peak_N], rows: lower_m_s, columns: hs, statistic: mpm}
  - {name: slack, metrics: [slack_events], rows: lower_m_s, columns: hs, statistic: mean}
  - {name: min_tension, metrics: [min_tension_N], rows: lower_m_s, columns: hs, statistic: min}
plots:
  - {metric: slamming_peak_N, x: lower_m_s, lines: hs, statistic: mpm}
  - {metric: min_tension_N, x: lower_m_s, lines: hs, statistic: min}
