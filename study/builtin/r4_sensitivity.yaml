name: r4_sensitivity
description: R4 WS4 at Hs 0.5 m, Tp 10 s - which assumed inputs set the relative surge and sway at the mating point (seed 002 Table 6)
# Our r4_table6 gives the first impacts of Table 6 within a few per cent, but relative surge and
# sway at the mating point 3-6 and 50-100 times smaller. This study varies, one or two at a time,
# the inputs of the scene that seed 002 does not give (the gripper's and the stabbing guide's
# horizontal stiffness: its Fig. 6 curve is not published) and two it gives loosely (the wind of
# its Table 6 runs, the labels of its Table 4 DP gains), in the shortest winch setting, WS4
# (0.1 m/s from 200 s to 360 s), with seed 1. docs/reference-operations.md gives the finding.
# Nothing here changes the scene's defaults: a finding is not a reason to tune.
scene: r4_turbine_mating
set:
  environment.waves: {type: jonswap, hs: 0.5, tp: 10, gamma: 3.3, heading_deg: 0}
  environment.wind.gust: npd
  dynamic_positioning.0.filter.period: 10
  operation.lower.speed: 0.1
  operation.lower.at: 200
  operation.stop.at: 360
  simulation.duration: 460
axes:
  - name: variant
    columns:
      gripper_k: couplings.grippers.0.stiffness
      guide_k: couplings.docking_cones.2.stiffness
      wind_m_s: environment.wind.speed
      dp_surge_p: dynamic_positioning.0.gains.surge.p
      dp_surge_d: dynamic_positioning.0.gains.surge.d
    rows:
      scene_defaults: [1.0e7, 1.0e7, 0, 1.97e5, 4.4e6]
      gripper_1e6: [1.0e6, 1.0e7, 0, 1.97e5, 4.4e6]
      gripper_1e5: [1.0e5, 1.0e7, 0, 1.97e5, 4.4e6]
      guide_1e6: [1.0e7, 1.0e6, 0, 1.97e5, 4.4e6]
      guide_1e5: [1.0e7, 1.0e5, 0, 1.97e5, 4.4e6]
      gripper_1e6_guide_1e5: [1.0e6, 1.0e5, 0, 1.97e5, 4.4e6]
      wind_3_npd: [1.0e7, 1.0e7, 3, 1.97e5, 4.4e6]
      dp_table4_as_labelled: [1.0e7, 1.0e7, 0, 39478, 8.8e5]
seeds: [1]
keep_timeseries: false
case_timeout_s: 3600
collect:
  first_impact_s: mating.flange.first_impact_time_s
  rel_surge_m: mating.flange.max_relative_surge_m
  rel_sway_m: mating.flange.max_relative_sway_m
  rel_heave_m: mating.flange.max_relative_heave_after_impact_m
tables:
  - {name: sensitivity, metrics: [rel_surge_m, rel_sway_m, first_impact_s, rel_heave_m], rows: variant, columns: metric, statistic: mean}
published:
  - {metric: rel_surge_m, cell: {variant: scene_defaults}, value: 1.36, source: "seed 002 Table 6: WS4 maximum relative surge"}
  - {metric: rel_sway_m, cell: {variant: scene_defaults}, value: 0.66, source: "seed 002 Table 6: WS4 maximum relative sway"}
  - {metric: first_impact_s, cell: {variant: scene_defaults}, value: 237.7, source: "seed 002 Table 6: WS4 first impact time"}
  - {metric: rel_heave_m, cell: {variant: scene_defaults}, value: 0.589, source: "seed 002 Table 6: WS4 maximum relative heave after impact"}
