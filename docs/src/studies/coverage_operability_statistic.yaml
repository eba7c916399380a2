# Coverage file for the `operability:` block of docs/src/study-keys.md: a statistic of the seeds
# and criteria of every kind. Read by the block's own reader only.
operability:
  tp_s: [8, 10]
  heading_deg: [0, 90]
  hs_range_m: [0.5, 2.0]
  hs_tolerance_m: 0.1
  seeds: [1, 2, 3]
  combine: {statistic: percentile, percent: 90}
  initial_levels: 4
  criteria:
    - {name: wire, kind: max_channel, channel: main_wire.tension, limit: 2.0e6, from: 10}
    - {name: clear, kind: min_clearance, pair: [payload, deck], limit: 0.5}
    - {name: no_slack, kind: no_event, event: slack, subject: main_wire, limit: 0}
