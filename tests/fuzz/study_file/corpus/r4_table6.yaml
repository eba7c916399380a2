name: r4_table6
description: R4 winch settings WS1-WS7 at Hs 0.5 m, Tp 10 s, high-gain DP - seed 002 Table 6
# Seed 002 section 4.3: the lowering of the turbine assembly onto the spar with the seven winch
# settings of its Table 5 (16 m paid out at each speed from each start time), in one sea state:
# JONSWAP Hs 0.5 m, Tp 10 s from ahead (heading 0, the scene's +x), no wind; the DP gains are
# the scene's own (the stiffer set of Table 4) and its wave filter is tuned to Tp. One
# realisation as in the study (seed 1); each case runs 100 s past the winch's stop.
scene: r4_turbine_mating
set:
  environment.waves: {type: jonswap, hs: 0.5, tp: 10, gamma: 3.3, heading_deg: 0}
  dynamic_positioning.0.filter.period: 10
axes:
  - name: ws
    columns: {speed: operation.lower.speed, start: operation.lower.at}
    rows:
      WS1: [0.01, 200]
      WS2: [0.02, 200]
      WS3: [0.05, 200]
      WS4: [0.1, 200]
      WS5: [0.1, 250]
      WS6: [0.1, 300]
      WS7: [0.1, 350]
derived:
  - {name: stop, key: operation.stop.at, value: start + 16 / speed}
  - {key: simulation.duration, value: stop + 100}
seeds: [1]
keep_timeseries: false
case_timeout_s: 3600
collect:
  first_impact_s: mating.flange.first_impact_time_s
  reimpact_end_s: mating.flange.reimpact_end_time_s
  reimpact_duration_s: mating.flange.reimpact_duration_s
  paid_out_m: mating.flange.paid_out_at_first_impact_m
  rel_heave_m: mating.flange.max_relative_heave_after_impact_m
  rel_surge_m: mating.flange.max_relative_surge_m
  rel_sway_m: mating.flange.max_relative_sway_m
  max_wire_tension_N: channels.main_wire.tension.max
tables:
  - {name: table6, rows: metric, columns: ws, statistic: mean}
plots:
  - {metric: first_impact_s, x: start, lines: speed, statistic: mean}
published:
  - {metric: first_impact_s, cell: {ws: WS1}, value: 560.5, source: "seed 002 Table 6: First impact time"}
  - {metric: first_impact_s, cell: {ws: WS2}, value: 382.9, source: "seed 002 Table 6: First impact time"}
  - {metric: first_impact_s, cell: {ws: WS3}, value: 268.4, source: "seed 002 Table 6: First impact time"}
  - {metric: first_impact_s, cell: {ws: WS4}, value: 237.7, source: "seed 002 Table 6: First impact time"}
  - {metric: first_impact_s, cell: {ws: WS5}, value: 288, source: "seed 002 Table 6: First impact time"}
  - {metric: first_impact_s, cell: {ws: WS6}, value: 341.9, source: "seed 002 Table 6: First impact time"}
  - {metric: first_impact_s, cell: {ws: WS7}, value: 390.6, source: "seed 002 Table 6: First impact time"}
  - {metric: reimpact_end_s, cell: {ws: WS1}, value: 677.7, source: "seed 002 Table 6: End time of the re-impact"}
  - {metric: reimpact_end_s, cell: {ws: WS2}, value: 432.7, source: "seed 002 Table 6: End time of the re-impact"}
  - {metric: reimpact_end_s, cell: {ws: WS3}, value: 301.9, source: "seed 002 Table 6: End time of the re-impact"}
  - {metric: reimpact_end_s, cell: {ws: WS4}, value: 244.5, source: "seed 002 Table 6: End time of the re-impact"}
  - {metric: reimpact_end_s, cell: {ws: WS5}, value: 306.1, source: "seed 002 Table 6: End time of the re-impact"}
  - {metric: reimpact_end_s, cell: {ws: WS6}, value: 350.6, source: "seed 002 Table 6: End time of the re-impact"}
  - {metric: reimpact_end_s, cell: {ws: WS7}, value: 399.7, source: "seed 002 Table 6: End time of the re-impact"}
  - {metric: reimpact_duration_s, cell: {ws: WS1}, value: 117.2, source: "seed 002 Table 6: Duration of re-impact"}
  - {metric: reimpact_duration_s, cell: {ws: WS2}, value: 49.8, source: "seed 002 Table 6: Duration of re-impact"}
  - {metric: reimpact_duration_s, cell: {ws: WS3}, value: 33.5, source: "seed 002 Table 6: Duration of re-impact"}
  - {metric: reimpact_duration_s, cell: {ws: WS4}, value: 6.8, source: "seed 002 Table 6: Duration of re-impact"}
  - {metric: reimpact_duration_s, cell: {ws: WS5}, value: 18.1, source: "seed 002 Table 6: Duration of re-impact"}
  - {metric: reimpact_duration_s, cell: {ws: WS6}, value: 8.7, source: "seed 002 Table 6: Duration of re-impact"}
  - {metric: reimpact_duration_s, cell: {ws: WS7}, value: 9.1, source: "seed 002 Table 6: Duration of re-impact"}
  - {metric: paid_out_m, cell: {ws: WS1}, value: 3.605, source: "seed 002 Table 6: Wire paid out at first impact"}
  - {metric: paid_out_m, cell: {ws: WS2}, value: 3.658, source: "seed 002 Table 6: Wire paid out at first impact"}
  - {metric: paid_out_m, cell: {ws: WS3}, value: 3.42, source: "seed 002 Table 6: Wire paid out at first impact"}
  - {metric: paid_out_m, cell: {ws: WS4}, value: 3.77, source: "seed 002 Table 6: Wire paid out at first impact"}
  - {metric: paid_out_m, cell: {ws: WS5}, value: 3.8, source: "seed 002 Table 6: Wire paid out at first impact"}
  - {metric: paid_out_m, cell: {ws: WS6}, value: 4, source: "seed 002 Table 6: Wire paid out at first impact"}
  - {metric: paid_out_m, cell: {ws: WS7}, value: 4.1, source: "seed 002 Table 6: Wire paid out at first impact"}
  - {metric: rel_heave_m, cell: {ws: WS1}, value: 1.29, source: "seed 002 Table 6: Max relative heave after impact"}
  - {metric: rel_heave_m, cell: {ws: WS2}, value: 0.979, source: "seed 002 Table 6: Max relative heave after impact"}
  - {metric: rel_heave_m, cell: {ws: WS3}, value: 2.026, source: "seed 002 Table 6: Max relative heave after impact"}
  - {metric: rel_heave_m, cell: {ws: WS4}, value: 0.589, source: "seed 002 Table 6: Max relative heave after impact"}
  - {metric: rel_heave_m, cell: {ws: WS5}, value: 1.29, source: "seed 002 Table 6: Max relative heave after impact"}
  - {metric: rel_heave_m, cell: {ws: WS6}, value: 0.548, source: "seed 002 Table 6: Max relative heave after impact"}
  - {metric: rel_heave_m, cell: {ws: WS7}, value: 0.587, source: "seed 002 Table 6: Max relative heave after impact"}
  - {metric: rel_surge_m, cell: {ws: WS1}, value: 1.21, source: "seed 002 Table 6: Max relative surge"}
  - {metric: rel_surge_m, cell: {ws: WS2}, value: 1.78, source: "seed 002 Table 6: Max relative surge"}
  - {metric: rel_surge_m, cell: {ws: WS3}, value: 1.38, source: "seed 002 Table 6: Max relative surge"}
  - {metric: rel_surge_m, cell: {ws: WS4}, value: 1.36, source: "seed 002 Table 6: Max relative surge"}
  - {metric: rel_surge_m, cell: {ws: WS5}, value: 1.71, source: "seed 002 Table 6: Max relative surge"}
  - {metric: rel_surge_m, cell: {ws: WS6}, value: 1.99, source: "seed 002 Table 6: Max relative surge"}
  - {metric: rel_surge_m, cell: {ws: WS7}, value: 1.38, source: "seed 002 Table 6: Max relative surge"}
  - {metric: rel_sway_m, cell: {ws: WS1}, value: 0.76, source: "seed 002 Table 6: Max relative sway"}
  - {metric: rel_sway_m, cell: {ws: WS2}, value: 0.55, source: "seed 002 Table 6: Max relative sway"}
  - {metric: rel_sway_m, cell: {ws: WS3}, value: 0.49, source: "seed 002 Table 6: Max relative sway"}
  - {metric: rel_sway_m, cell: {ws: WS4}, value: 0.66, source: "seed 002 Table 6: Max relative sway"}
  - {metric: rel_sway_m, cell: {ws: WS5}, value: 0.42, source: "seed 002 Table 6: Max relative sway"}
  - {metric: rel_sway_m, cell: {ws: WS6}, value: 0.51, source: "seed 002 Table 6: Max relative sway"}
  - {metric: rel_sway_m, cell: {ws: WS7}, value: 0.41, source: "seed 002 Table 6: Max relative sway"}
