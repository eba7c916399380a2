name: r2a_slew
description: R2a - the 120 t manifold lifted off the deck of the 160.5 m crane vessel and slewed out over the sea - pendulum angle
# Seed 000 Table 2: the manifold rests on the deck under the crane tip (slew 180 deg: 23.78 m
# aft of the pedestal). The winch hoists it 5 m at 0.2 m/s from t = 2 s, then the crane slews
# 90 deg to put it over the sea (centre 23.78 m off the centreline, 4 m clear of the hull side) at
# the moving speed, the action named slew_out (--set operation.slew_out.rate_deg=4; the crane
# allows up to 5 deg/s and 0.5 deg/s^2), and holds it there. Waves: --set environment.waves.hs=...
# Assumed (not in the study): a 15 t hook; the wire reeving as one wire of EA 1e9 N; four
# 11.4 m slings of EA 1e8 N to the frame's top corners (8 m under the hook); hoisting speed
# 0.2 m/s, slew speed 2 deg/s. Stiffest body: the hook, omega dt = 0.59 at dt = 0.01 s.
simulation:
  dt: 0.01
  duration: 100
  seed: 1
output:
  interval: 0.1
environment:
  water: {density: 1025, depth: 200}
  waves: {type: jonswap, hs: 1.0, tp: 8, heading_deg: 90, components: 30}
  wave_ramp: 5
bodies:
  - include: parts/r2_vessel.yaml
    position: [0, 0, 0]
  - include: parts/r2_manifold.yaml
    # on the deck (z = 4.8) with 5 mm to settle
    position: [-23.783, 0, 7.805]
  - name: hook
    mass_t: 15
    shapes: [{type: sphere, radius: 0.8}]
    position: [-23.783, 0, 18.8]
    locked: [rx, ry, rz]
    colour: [0.2, 0.2, 0.2]
lifting:
  cranes:
    - {include: parts/r2_crane.yaml, slew_deg: 180}
  wires:
    - name: main_wire
      crane: crane
      end_body: hook
      EA: 1.0e9
      damping_fraction: 0.01
      # hanging in equilibrium 38.34 m under the tip
      winch: {length: 38.331, min_length: 10, max_speed: 0.5, acceleration: 0.1}
  slings:
    - {name: sling_1, hook: hook, payload: manifold, lift_point: [5.7, 5.7, 3], length: 11.4, EA: 1.0e8, damping_fraction: 0.01}
    - {name: sling_2, hook: hook, payload: manifold, lift_point: [-5.7, 5.7, 3], length: 11.4, EA: 1.0e8, damping_fraction: 0.01}
    - {name: sling_3, hook: hook, payload: manifold, lift_point: [-5.7, -5.7, 3], length: 11.4, EA: 1.0e8, damping_fraction: 0.01}
    - {name: sling_4, hook: hook, payload: manifold, lift_point: [5.7, -5.7, 3], length: 11.4, EA: 1.0e8, damping_fraction: 0.01}
operation:
  - {name: hoist, at: 2, winch: main_wire, speed: -0.2}
  - {name: stop, when: "manifold.z > 12.8", winch: main_wire, speed: 0}
  - {name: slew_out, when: "manifold.z > 12.8", slew: crane, to_deg: 90, rate_deg: 2}
contacts:
  all_pairs: false
  force_pairs: [[manifold, vessel]]
  clearance_pairs: [[manifold, vessel]]
  lift_pairs: [[manifold, vessel]]
  hoist_start: 2
criteria:
  - {name: pendulum_angle, kind: max_channel, channel: manifold.pendulum_angle, limit: 0.0873}
  - {name: hull_clearance, kind: min_clearance, pair: [manifold, vessel], limit: 1.0, from: 40}
  # from 10 s: the slings take up the load one by one at hook-up (lift-off at about 4 s)
  - {name: no_slack, kind: no_event, event: slack, from: 10}
video:
  speed: 2
  overlay: [manifold.pendulum_angle, crane.slew, main_wire.tension]
  cameras:
    - {name: quarter, position: [-90, 70, 55], target: [-8, 8, 12], fov_deg: 50}
