name: r2b_splash_zone
description: R2b - the 120 t manifold lowered through the splash zone beside the 160.5 m crane vessel - buoyancy, slamming, drag, wire tension, slack
# Seed 000 Table 2: the manifold hangs over the sea from the crane slewed out (tip 23.78 m off
# the centreline), its bottom 2 m above the water. After 5 s the winch lowers it at the
# hoisting speed, the action named lower (--set operation.lower.speed=0.5), and stops with its
# top 7 m under the surface. Waves: --set environment.waves.hs=..., .tp=..., .heading_deg=...
# Assumed (not in the study): as r2a_slew (15 t hook, wire EA 1e9 N, slings EA 1e8 N, here
# 11.357 m long, k0 2e7 N/m); the vessel ballasted to float upright with the load out (cog
# 0.137 m towards -y: 23,465 t x 0.137 m = 135 t x 23.78 m); lowering at 0.3 m/s; a JONSWAP
# sea Hs 1.5 m, Tp 8 s, abeam. The manifold's buoyancy, added mass, drag and slamming are in
# parts/r2_manifold.yaml.
simulation:
  dt: 0.01
  duration: 60
  seed: 1
output:
  interval: 0.05
environment:
  water: {density: 1025, depth: 200}
  waves: {type: jonswap, hs: 1.5, tp: 8, heading_deg: 90, components: 30}
  wave_ramp: 5
bodies:
  - include: parts/r2_vessel.yaml
    cog: [0, -0.1368, -3.0]
    position: [0, 0, 0]
  - include: parts/r2_manifold.yaml
    position: [0, 23.783, 5]
  - name: hook
    mass_t: 15
    shapes: [{type: sphere, radius: 0.8}]
    # the slings stretched 0.048 m under the manifold: 8.068 m over the lift points
    position: [0, 23.783, 16.068]
    locked: [rx, ry, rz]
    colour: [0.2, 0.2, 0.2]
lifting:
  cranes:
    - {include: parts/r2_crane.yaml, slew_deg: 90}
  wires:
    - name: main_wire
      crane: crane
      end_body: hook
      EA: 1.0e9
      damping_fraction: 0.01
      # hanging in equilibrium: 41.076 m under the tip less the 0.121 m stretch under 135 t
      winch: {length: 40.955, min_length: 10, max_speed: 0.5, acceleration: 0.1}
  slings:
    - {name: sling_1, hook: hook, payload: manifold, lift_point: [5.7, 5.7, 3], length: 11.357, EA: 1.0e8, damping_fraction: 0.01}
    - {name: sling_2, hook: hook, payload: manifold, lift_point: [-5.7, 5.7, 3], length: 11.357, EA: 1.0e8, damping_fraction: 0.01}
    - {name: sling_3, hook: hook, payload: manifold, lift_point: [-5.7, -5.7, 3], length: 11.357, EA: 1.0e8, damping_fraction: 0.01}
    - {name: sling_4, hook: hook, payload: manifold, lift_point: [5.7, -5.7, 3], length: 11.357, EA: 1.0e8, damping_fraction: 0.01}
operation:
  - {name: lower, at: 5, winch: main_wire, speed: 0.3}
  - {name: stop, when: "manifold.z < -10", winch: main_wire, speed: 0}
contacts:
  all_pairs: false
  clearance_pairs: [[manifold, vessel]]
criteria:
  - {name: no_slack, kind: no_event, event: slack}
  - {name: wire_tension, kind: max_channel, channel: main_wire.tension, limit: 3.0e6}
  - {name: hull_clearance, kind: min_clearance, pair: [manifold, vessel], limit: 1.0}
video:
  speed: 2
  overlay: [main_wire.tension, manifold.slamming.fz, manifold.hydrostatic.fz, manifold.z]
  cameras:
    - {name: side, position: [-60, 70, 12], target: [0, 22, -2], fov_deg: 45}
