name: r4_table7
description: R4 sea states EC1-EC4 x Tp 7-12 s, lowering at 0.05 m/s - the maxima of seed 002 Figs. 16-17
# Seed 002 section 4.4, Table 7: JONSWAP seas from ahead with Hs 0.5, 1, 1.5, 2 m and wind 3, 5,
# 7, 8 m/s (NPD gusts), each at Tp 7 to 12 s; the winch lowers at 0.05 m/s from 200 s to 520 s
# (WS3's timing); the DP wave filter is tuned to Tp. One realisation per sea state as in the
# study; each case runs to 620 s. The study gives these maxima only in figures; its text says
# the bumper force peaks at about the assembly's weight (1,302 t) at Hs 0.5 m.
scene: r4_turbine_mating
set:
  environment.waves: {type: jonswap, hs: 0.5, tp: 10, gamma: 3.3, heading_deg: 0}
  environment.wind.gust: npd
  operation.lower.speed: 0.05
  operation.stop.at: 520
  simulation.duration: 620
axes:
  - name: ec
    columns: {hs: environment.waves.hs, wind: environment.wind.speed}
    rows:
      EC1: [0.5, 3]
      EC2: [1.0, 5]
      EC3: [1.5, 7]
      EC4: [2.0, 8]
  - name: tp
    key: environment.waves.tp
    range: {from: 7, to: 12, step: 1}
derived:
  - {key: dynamic_positioning.0.filter.period, value: tp}
seeds: [1]
keep_timeseries: false
case_timeout_s: 3600
collect:
  bumper_lower_N: couplings.bumpers_lower.max_force_N
  bumper_upper_N: couplings.bumpers_upper.max_force_N
  wire_tension_N: lifting_gear.main_wire.max_tension_N
  gripper_N: couplings.gripper.max_force_N
  cone_lower_N: couplings.cone_lower.max_force_N
  cone_upper_N: couplings.cone_upper.max_force_N
  rel_surge_m: mating.flange.max_relative_surge_m
  rel_sway_m: mating.flange.max_relative_sway_m
  rel_heave_velocity_m_s: mating.flange.max_relative_heave_velocity_m_s
tables:
  - {name: fig17_bumper_lower, metrics: [bumper_lower_N], rows: tp, columns: ec, statistic: max}
  - {name: fig17_wire_tension, metrics: [wire_tension_N], rows: tp, columns: ec, statistic: max}
  - {name: fig17_gripper, metrics: [gripper_N], rows: tp, columns: ec, statistic: max}
  - {name: fig16_relative_motions, metrics: [rel_surge_m, rel_sway_m, rel_heave_velocity_m_s], rows: tp, columns: ec, statistic: max}
plots:
  - {metric: bumper_lower_N, x: tp, lines: hs, statistic: max}
  - {metric: wire_tension_N, x: tp, lines: hs, statistic: max}
  - {metric: gripper_N, x: tp, lines: hs, statistic: max}
published:
  - {metric: bumper_lower_N, cell: {ec: EC1, tp: 10}, statistic: max, value: 1.2773e7, source: "seed 002 section 4.4: about the assembly's weight, 1,302 t x 9.81 m/s^2, at Hs 0.5 m"}
