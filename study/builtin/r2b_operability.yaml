name: r2b_operability
description: R2b operability - the largest Hs for lowering the manifold through the splash zone, Tp 6-12 s, abeam and head seas, slack and slamming criteria
# Seed 000 section 3 ("crossing the splash zone"): the 120 t manifold lowered at 0.3 m/s through
# the surface beside the crane vessel (scene r2b_splash_zone, 60 s). `moonpool operability
# r2b_operability` searches, for each Tp and heading, the largest Hs at which every seed passes:
# - no_slack: no slack event in the main wire or the slings (DNV-RP-H103 4.7.2: slack slings are
#   not acceptable in the splash zone);
# - slamming: the manifold's vertical slamming force at most 0.9 x its minimum static weight,
#   the submerged one (1,177 kN in air less 302 kN buoyancy of its 30 m^3: 875 kN), the
#   DNV-RP-H103 4.7.2 slack criterion applied to the slamming load: 787.5 kN.
# Four periods across the sea states of the source study, abeam (90: the waves travel towards
# the manifold's side of the vessel) and head seas (180), three seeds: 8 cells x 3 seeds, at most
# about ten Hs levels each. The study gives no operability figures: there is nothing published to
# compare.
scene: r2b_splash_zone
keep_timeseries: false
case_timeout_s: 600
operability:
  tp_s: [6, 8, 10, 12]
  heading_deg: [90, 180]
  hs_range_m: [0.5, 4.0]
  hs_tolerance_m: 0.05
  seeds: 3
  combine: all
  criteria:
    - {name: no_slack, kind: no_event, event: slack, limit: 0}
    - {name: slamming, kind: max_channel, channel: manifold.slamming.fz, limit: 7.875e5}
