name: coverage_gear_and_couplings
description: Coverage - tuggers, springs, sea fastenings, linear mooring, DP setpoints and the script actions the built-in scenes leave out (docs/scene-keys.md)
# Reaches the keys of docs/scene-keys.md that the built-in scenes leave out. A vessel held in
# heave, roll and pitch, a crane with a hook on a wire and two tuggers, a box fastened to the deck
# (released by the script), a buoy the script grips, a spring and a rope, a linear mooring and DP.
simulation:
  dt: 0.01
  duration: 2
environment:
  water: {density: 1025, depth: 100}
bodies:
  - name: vessel
    mass_t: 5000
    shapes: [{type: box, size: [60, 20, 8]}]
    locked: [z, rx, ry]
  - name: hook
    mass_t: 5
    shapes: [{type: sphere, radius: 0.5}]
    position: [41.21, 0, 20]
    locked: [rx, ry, rz]
  - name: box
    mass_t: 50
    shapes: [{type: box, size: [4, 4, 2]}]
    position: [0, 0, 5]
  - name: buoy
    mass_t: 20
    shapes: [{type: cylinder, radius: 1, length: 2}]
    position: [50, 0, 0]
    locked: [z, rx, ry, rz]
lifting:
  cranes:
    - {name: crane, vessel: vessel, pedestal: [20, 0, 4], tower_height: 5, boom_length: 30, slew_deg: 0, luff_deg: 45,
       min_luff_deg: 20, max_luff_deg: 80, max_luff_rate: 0.05, max_luff_acceleration: 0.05}
  wires:
    - {name: wire, crane: crane, end_body: hook, EA: 1.0e8, damping_fraction: 0.01,
       winch: {length: 10.2, min_length: 2, max_speed: 1, acceleration: 0.5}}
  tuggers:
    - {name: tug_1, anchor_body: vessel, anchor: [10, 0, 4], body: hook, point: [0, 0, 0], mode: constant_tension, tension: 1.0e4}
    - {name: tug_2, anchor: [41, 20, 20], body: hook, mode: spring, stiffness: 1.0e4, length: 20, damping_fraction: 0.01}
operation:
  - {name: luff_up, at: 0.2, luff: crane, to_deg: 46, rate_deg: 1}
  - {name: compensate, at: 0.5, heave_compensation: wire, on: true}
  - {name: let_go, at: 1.0, release: fastening}
  - {name: grip, at: 1.2, engage: gripper}
  - {name: move, at: 1.5, setpoint: vessel, position: [1, 0], heading_deg: 0}
couplings:
  springs:
    - {name: spring, body_a: vessel, point_a: [0, 0, 4], body_b: box, point_b: [0, 0, -1], rest_length: 0.5,
       stiffness: 1.0e5, damping: 1.0e3, mode: both}
    - {name: rope, point_a: [60, 0, 0], body_b: buoy, point_b: [0, 0, 0], curve: [[0, 0], [1, 1.0e4]], mode: tension_only}
  sea_fastenings:
    - {name: fastening, body_a: vessel, body_b: box, stiffness: 0, rotational_stiffness: 0, damping_ratio: 0.7}
  grippers:
    - {name: gripper, body_a: vessel, point_a: [30, 0, 0], body_b: buoy, point_b: [0, 0, 0], stiffness: 1.0e5, engaged: false}
  bumpers:
    - {name: fender, body_a: box, point_a: [0, 0, -1], body_b: vessel, surface: plane, surface_point: [0, 0, 4],
       normal: [0, 0, 1], radius: 0.1, stiffness: 1.0e6}
mooring:
  linear:
    - body: vessel
      reference: [0, 0, 0]
      stiffness: [[1.0e5, 0, 0, 0, 0, 0], [0, 1.0e5, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],
                  [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 1.0e8]]
      pretension: [0, 0, 0, 0, 0, 0]
dynamic_positioning:
  - vessel: vessel
    setpoint: [0, 0]
    heading_deg: 0
    gains: {surge: {p: 1.0e5, d: 1.0e6}, sway: {p: 1.0e5, d: 1.0e6}, yaw: {p: 1.0e8, d: 1.0e9}}
    thrusters:
      - {name: azimuth, kind: azimuth, position: [-25, 0, -4], max_thrust: 2.0e5, max_azimuth_rate_deg: 10, azimuth_deg: 0}
      - {name: tunnel, kind: tunnel, position: [25, 0, -4], max_thrust: 1.0e5, direction_deg: 90}
