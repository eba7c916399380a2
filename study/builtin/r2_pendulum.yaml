name: r2_pendulum
description: R2a slew speed 1-4 deg/s against the manifold's pendulum angle, Hs 0.5 and 1 m, three seeds
# Seed 000 section 3 ("lifting in the air"): the 120 t manifold is slewed out over the sea at a
# given moving speed and its pendulum angle is analysed; the study shows it only in figures, so
# there are no published figures to compare. The scene's JONSWAP sea (Tp 8 s, abeam) at two
# heights.
scene: r2a_slew
axes:
  - name: hs
    key: environment.waves.hs
    values: [0.5, 1.0]
  - name: slew_deg_s
    key: operation.slew_out.rate_deg
    values: [1, 2, 3, 4]
seeds: [1, 2, 3]
collect:
  pendulum_max_deg: {path: channels.manifold.pendulum_angle.max, scale: 57.29577951308232}
  pendulum_mean_deg: {path: channels.manifold.pendulum_angle.mean, scale: 57.29577951308232}
  wire_tension_max_N: channels.main_wire.tension.max
tables:
  - {name: pendulum, metrics: [pendulum_max_deg], rows: slew_deg_s, columns: hs, statistic: mean}
  - {name: pendulum_over_seeds, metrics: [pendulum_max_deg], rows: slew_deg_s, columns: statistic}
plots:
  - {metric: pendulum_max_deg, x: slew_deg_s, lines: hs, statistic: mean}
