name: r4_turbine_mating
description: R4 - a 1,302 t wind-turbine assembly lowered from a catamaran on DP onto a moored spar - first impact, re-impacts, load transfer, relative motions
# Seed 002: the catamaran (parts/r4_catamaran.yaml, B at (64, 0, 0)) holds the turbine assembly
# (parts/r4_turbine.yaml) over the spar (parts/r4_spar.yaml, at the origin, in the slot between
# the demihulls at the stern) on the crane's wire, a 3-DOF hook and four slings; two docking cones
# on the vessel keep the assembly upright (guide pins 25 m and 40 m above its bottom), a gripper
# at the stern holds the spar horizontally, sixteen bumpers take the landing, and three OC3
# Hywind catenary lines moor the spar. Calm water: the winch lowers at 0.01 m/s from 200 s to
# 1800 s (WS1, 16 m); the bumpers meet after 3.6 m, the spar then takes the weight and sinks
# m / (rho A_wp) = 8.25 m.
# Winch settings (Table 5): WS2 --set operation.lower.speed=0.02 --set operation.stop.at=1000;
# WS3 0.05 / 520; WS4 0.1 / 360; WS5-WS7 speed 0.1 with operation.lower.at=250, 300, 350 and
# operation.stop.at=410, 460, 510. Sea states (Table 7): EC1-EC4 --set environment.waves.hs=0.5,
# 1, 1.5, 2 --set environment.waves.tp=7..12 --set environment.wind.speed=3, 5, 7, 8
# --set environment.wind.gust=npd --set dynamic_positioning.0.filter.period=TP with lowering 0.05 m/s
# (WS3). Softer DP gains (Table 4):
# --set dynamic_positioning.0.gains.surge.p=39478 --set dynamic_positioning.0.gains.surge.d=8.8e5.
# Assumed (not in the study), besides what the parts say: water depth 320 m (OC3); crane tip
# 182 m above the water right over the spar (the study replaces the crane by a winch at the tip),
# crane flexibility k0 1e8 N/m; wire EA 1e10 N (reeved block), slings EA 1e9 N; a 150 t hook 25 m
# above four lift points on a yoke at 112 m up the tower, 10 m apart; docking cones 5e6 N/m,
# 2e5 N s/m; gripper 1e7 N/m, 1e6 N s/m, 5 m above the water; DP thrusters and the sway and yaw
# gains. Stiffest body: the hook, omega dt = 0.79 at dt = 0.02 s (0.02 s for 50x real time: the
# wave kinematics at the hulls' panel vertices are most of the cost).
simulation:
  dt: 0.02
  duration: 2100
  seed: 1
output:
  interval: 0.5
environment:
  water: {density: 1025, depth: 320}
  # calm water; the sea states set environment.waves (JONSWAP by default, heading 0: along +x)
  wave_ramp: 20
  # seed 002: power law alpha 0.11 (eq. 3), NPD gusts (eq. 2) taken at the hub height
  wind: {speed: 0, heading_deg: 0, profile: power_law, alpha: 0.11, gust: none, gust_height: 144}
bodies:
  - include: parts/r4_catamaran.yaml
    position: [64, 0, 0]
  - include: parts/r4_spar.yaml
    position: [0, 0, 0]
  - include: parts/r4_turbine.yaml
    position: [0, 0, 25]
  - name: hook
    mass_t: 150
    shapes: [{type: sphere, radius: 1.5}]
    # hanging in equilibrium 25 m above the lift points (z 137)
    position: [0, 0, 162]
    locked: [rx, ry, rz]
    colour: [0.2, 0.2, 0.2]
lifting:
  cranes:
    # the tip right above the spar, 182 m up (vessel frame: x = -64)
    - {name: crane, vessel: catamaran, pedestal: [-64, 0, 6], tower_height: 156, boom_length: 20, luff_deg: 90, max_luff_deg: 90, k0: 1.0e8}
  wires:
    - name: main_wire
      crane: crane
      end_body: hook
      EA: 1.0e10
      damping_fraction: 0.01
      # 19.829 m unstretched: stretched 0.171 m under the 1,452 t it holds
      winch: {length: 19.829, min_length: 5, max_length: 60, max_speed: 0.2, acceleration: 0.05}
  # 25.894 m unstretched: 25.98 m (25 m high, 7.07 m out) under a quarter of the weight each
  slings:
    - {name: sling_1, hook: hook, payload: turbine, lift_point: [5, 5, 112], length: 25.894, EA: 1.0e9, damping_fraction: 0.01}
    - {name: sling_2, hook: hook, payload: turbine, lift_point: [-5, 5, 112], length: 25.894, EA: 1.0e9, damping_fraction: 0.01}
    - {name: sling_3, hook: hook, payload: turbine, lift_point: [-5, -5, 112], length: 25.894, EA: 1.0e9, damping_fraction: 0.01}
    - {name: sling_4, hook: hook, payload: turbine, lift_point: [5, -5, 112], length: 25.894, EA: 1.0e9, damping_fraction: 0.01}
operation:
  - {name: lower, at: 200, winch: main_wire, speed: 0.01}
  - {name: stop, at: 1800, winch: main_wire, speed: 0}
couplings:
  # anti-tipping: guide pins on the assembly's axis 25 m and 40 m above its bottom in vertical
  # cones on the vessel reaching 20 m below them (the pins slide down 14 m while the spar sinks
  # and the stern rises); a plain centring spring (the study's curve, Fig. 6, is not published)
  docking_cones:
    - {name: cone_lower, pin_body: turbine, pin: [0, 0, 25], cone_body: catamaran, bottom: [-64, 0, 30], axis: [0, 0, 1], capture_length: 25, stiffness: 5.0e6, damping: 2.0e5}
    - {name: cone_upper, pin_body: turbine, pin: [0, 0, 40], cone_body: catamaran, bottom: [-64, 0, 45], axis: [0, 0, 1], capture_length: 25, stiffness: 5.0e6, damping: 2.0e5}
    # assumed: a stabbing guide centres the flange on the spar top (the bumpers push only along
    # the spar's axis, so without it waves slide the landed flange off the top and the assembly
    # tips); a funnel 2 m tall on the spar top, 1 m radius at its mouth, 2 cm at the top face,
    # taking the flange's centre when it enters within 3 m of the axis
    - {name: stab_guide, pin_body: turbine, pin: [0, 0, 0], cone_body: spar, bottom: [0, 0, 21.15], axis: [0, 0, 1], capture_length: 2, capture_radius: 3, mouth_radius: 1.0, bottom_radius: 0.02, stiffness: 1.0e7, damping: 1.0e5}
  # vessel stern to spar, horizontal only (passive rollers leave the spar free vertically)
  grippers:
    - {name: gripper, body_a: catamaran, point_a: [-64, 0, 5], body_b: spar, point_b: [0, 0, 5], stiffness: 1.0e7, damping: 1.0e6}
  # seed 002 Table 2: 8 bumpers on the spar top against the flange, 8 on the flange against the
  # spar top, radius 0.25 m, 1e7 N/m and 1200 N s/m each, on rings of 3.5 m radius
  bumpers:
    - name: bumpers_lower
      body_a: spar
      points: [[3.5, 0, 21.15], [2.4749, 2.4749, 21.15], [0, 3.5, 21.15], [-2.4749, 2.4749, 21.15],
               [-3.5, 0, 21.15], [-2.4749, -2.4749, 21.15], [0, -3.5, 21.15], [2.4749, -2.4749, 21.15]]
      body_b: turbine
      surface: plane
      surface_point: [0, 0, 0]
      normal: [0, 0, -1]
      half_lengths: [4.15, 4.15]
      radius: 0.25
      stiffness: 1.0e7
      damping: 1200
    - name: bumpers_upper
      body_a: turbine
      points: [[3.2336, 1.3394, 0], [1.3394, 3.2336, 0], [-1.3394, 3.2336, 0], [-3.2336, 1.3394, 0],
               [-3.2336, -1.3394, 0], [-1.3394, -3.2336, 0], [1.3394, -3.2336, 0], [3.2336, -1.3394, 0]]
      body_b: spar
      surface: plane
      surface_point: [0, 0, 21.15]
      normal: [0, 0, 1]
      half_lengths: [4.75, 4.75]
      radius: 0.25
      stiffness: 1.0e7
      damping: 1200
# OC3 Hywind's lines (Jonkman 2010: 902.2 m, 698.094 N/m in water, EA 384.243 MN, anchors 853.87 m
# from the axis at 320 m), 120 deg apart, one along +x; the fairleads at this spar's keel, 7 m out,
# the anchors moved out by the same 1.8 m
mooring:
  lines:
    - {name: line_1, body: spar, fairlead: [7, 0, -70], anchor: [855.67, 0, -320], length: 902.2, weight_in_water: 698.094, EA: 384.243e6}
    - {name: line_2, body: spar, fairlead: [-3.5, 6.0622, -70], anchor: [-427.835, 741.032, -320], length: 902.2, weight_in_water: 698.094, EA: 384.243e6}
    - {name: line_3, body: spar, fairlead: [-3.5, -6.0622, -70], anchor: [-427.835, -741.032, -320], length: 902.2, weight_in_water: 698.094, EA: 384.243e6}
# seed 002 Table 4: surge P and D as a parameter (the stiffer set here; its labels read as
# swapped, since the text has the stiffer gains limit the backward motion to 2.1 m); sway the
# same (assumed), yaw for a 0.1 rad/s natural frequency at 0.8 of critical (assumed)
dynamic_positioning:
  - vessel: catamaran
    # a notch at the wave period (set it to the sea state's Tp): a low pass's lag (40 s: 18 deg at
    # the 200 s surge-pitch mode of vessel, spar and turbine) takes the damping the D gain gives
    # that mode, which then grows until the turbine tips over
    filter: {kind: notch, period: 10, damping: 0.5}
    gains:
      surge: {p: 1.97e5, d: 4.4e6}
      sway: {p: 1.97e5, d: 4.4e6}
      yaw: {p: 1.0e9, d: 1.6e10}
    # assumed: four 500 kN tunnel thrusters in the hulls at bow and stern, two 1,000 kN main
    # propellers at the sterns (seed 002 gives the count, not the capacity)
    thrusters:
      - {name: tunnel_bow_port, kind: tunnel, position: [60, 22.9175, -6], max_thrust: 5.0e5, max_thrust_rate: 1.0e5}
      - {name: tunnel_bow_stbd, kind: tunnel, position: [60, -22.9175, -6], max_thrust: 5.0e5, max_thrust_rate: 1.0e5}
      - {name: tunnel_stern_port, kind: tunnel, position: [-60, 22.9175, -6], max_thrust: 5.0e5, max_thrust_rate: 1.0e5}
      - {name: tunnel_stern_stbd, kind: tunnel, position: [-60, -22.9175, -6], max_thrust: 5.0e5, max_thrust_rate: 1.0e5}
      - {name: main_port, kind: fixed, position: [-70, 22.9175, -6], max_thrust: 1.0e6, reverse_fraction: 0.6, max_thrust_rate: 2.0e5}
      - {name: main_stbd, kind: fixed, position: [-70, -22.9175, -6], max_thrust: 1.0e6, reverse_fraction: 0.6, max_thrust_rate: 2.0e5}
# the flange centre against the spar top centre; contact through the sixteen bumpers
mating:
  name: flange
  body_a: turbine
  point_a: [0, 0, 0]
  body_b: spar
  point_b: [0, 0, 21.15]
  contact_channels: [bumpers_lower.force, bumpers_upper.force]
  paid_out_channel: main_wire.paid_out
contacts:
  all_pairs: false
criteria:
  # assumed: the wire's safe working load with a 1.5 dynamic factor on the 1,452 t it holds
  - {name: wire_tension, kind: max_channel, channel: main_wire.tension, limit: 2.14e7}
video:
  enabled: false
  speed: 30
  overlay: [main_wire.tension, flange.heave, flange.contact_force, catamaran.x, spar.z]
  cameras:
    - {name: side, position: [-60, -260, 90], target: [20, 0, 60], fov_deg: 50}
