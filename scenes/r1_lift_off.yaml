name: r1_lift_off
description: R1 - the 1,000 t jacket lifted off a transport barge by the 83 m crane vessel alongside - lift-off, re-contact, clearance
# Seed 000 Table 1: the OSV (83 x 44 m, 14,973 t, 86 m boom, 1,800 t crane) and the transport
# barge (122.45 x 30.5 m) float side by side 23.25 m apart (OSV side at y = 22, barge centre at
# y = 22 + 23.25 + 30.5 / 2 = 60.5). The 70 x 20 x 20 m, 1,000 t jacket lies on the barge deck
# and hangs from the hook on four slings. The winch takes the load from t = 5 s at the hoisting
# speed (the action named hoist: --set operation.hoist.speed=-0.1) and stops with the jacket
# 8 m clear. Waves: --set environment.waves.hs=..., .tp=..., .heading_deg=...
# Assumed (not in the study): crane pedestal 16 m to starboard of the OSV centreline on deck
# (z = 2.4), tower 20 m, boom luffed to 58.84 deg so the tip (z = 96.0) stands over the jacket
# (reach 44.5 m); crane flexibility k0 = 5e7 N/m; the 1,800 t block's wire reeving as one wire
# of EA 5e9 N (k = 3.5e7 N/m with k0 at 44 m), slings EA 2e9 N; a 50 t hook (like a real
# 1,800 t crane block); hoisting speed 0.2 m/s. Stiffest body: the hook, omega dt = 0.69 at
# dt = 0.01 s.
simulation:
  dt: 0.01
  duration: 60
  seed: 1
output:
  interval: 0.1
environment:
  water: {density: 1025, depth: 100}
  waves: {type: jonswap, hs: 1.0, tp: 8, heading_deg: 90, components: 30}
  wave_ramp: 5
bodies:
  - include: parts/r1_osv.yaml
    position: [0, 0, 0]
  - include: parts/r1_barge.yaml
    position: [0, 60.5, 0]
  - name: jacket
    mass_t: 1000
    # the lattice jacket lying on its side as its 70 x 20 x 20 m envelope box (contact only: it
    # stays above the water, so it has no hydro); mass spread as a uniform solid (assumed)
    shapes: [{type: box, size: [70, 20, 20]}]
    # on the deck (z = 1.861) with 2 mm to settle
    position: [0, 60.5, 11.863]
    friction: 0.6
    colour: [0.95, 0.75, 0.15]
    # drawn as what it is: four legs along its length, X-braced in four bays
    visual: {kind: lattice, bays: 4}
  - name: hook
    mass_t: 50
    shapes: [{type: sphere, radius: 1.5}]
    # hanging in equilibrium under the tip on the 44.12 m wire, 30 m over the lift points
    position: [0, 60.5, 51.87]
    locked: [rx, ry, rz]
    colour: [0.2, 0.2, 0.2]
lifting:
  cranes:
    - {name: crane, vessel: osv, pedestal: [0, 16, 2.4], tower_height: 20, boom_length: 86, slew_deg: 90, luff_deg: 58.8392, k0: 5.0e7}
  wires:
    - name: main_wire
      crane: crane
      end_body: hook
      EA: 5.0e9
      damping_fraction: 0.01
      winch: {length: 44.1165, min_length: 30, max_speed: 0.5, acceleration: 0.1}
  # lift points on the jacket's top face, 50 m x 16 m apart; slings 40 m (0.14 m slack at rest)
  slings:
    - {name: sling_1, hook: hook, payload: jacket, lift_point: [25, 8, 10], length: 40, EA: 2.0e9, damping_fraction: 0.01}
    - {name: sling_2, hook: hook, payload: jacket, lift_point: [-25, 8, 10], length: 40, EA: 2.0e9, damping_fraction: 0.01}
    - {name: sling_3, hook: hook, payload: jacket, lift_point: [-25, -8, 10], length: 40, EA: 2.0e9, damping_fraction: 0.01}
    - {name: sling_4, hook: hook, payload: jacket, lift_point: [25, -8, 10], length: 40, EA: 2.0e9, damping_fraction: 0.01}
operation:
  - {name: hoist, at: 5, winch: main_wire, speed: -0.2}
  - {name: stop, when: "jacket.z > 19.87", winch: main_wire, speed: 0}
contacts:
  all_pairs: false
  force_pairs: [[jacket, barge]]
  clearance_pairs: [[jacket, barge]]
  lift_pairs: [[jacket, barge]]
  hoist_start: 5
criteria:
  - {name: no_recontact, kind: no_event, event: contact_start, subject: jacket.barge, from: 5}
  - {name: wire_tension, kind: max_channel, channel: main_wire.tension, limit: 1.766e7}
  - {name: no_slack, kind: no_event, event: slack, from: 5}
video:
  speed: 2
  overlay: [main_wire.tension, contact.jacket.barge.force, clearance.jacket.barge, barge.z]
  cameras:
    - {name: side, position: [-170, -40, 70], target: [0, 40, 40], fov_deg: 50}
