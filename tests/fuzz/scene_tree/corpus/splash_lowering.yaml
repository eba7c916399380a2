name: splash_lowering
description: A 60 t subsea box lowered through the splash zone on wire, hook and four slings - wire tension, slamming, slack
# A fixed (platform) crane: tip 15 m out at 30 m. The payload of splash_drop (4 x 4 x 3 m closed
# steel box, 60 t, 10.8 t submerged weight) hangs from a 5 t hook on four 6 m slings; the winch
# settles for 5 s, then pays out at 0.5 m/s through a JONSWAP sea (Hs 1.5 m, Tp 8 s) and stops
# with the payload 6 m down.
# Stiffnesses are softened from real steel wire (assumed) so that the 0.01 s step stays stable
# (omega dt = 0.6 on the hook): wire EA 1e8 N, slings EA 2e7 N.
simulation:
  dt: 0.01
  duration: 30
  seed: 3
output:
  interval: 0.05
environment:
  water: {density: 1025, depth: 50}
  waves: {type: jonswap, hs: 1.5, tp: 8, heading_deg: 0, components: 60}
  wave_ramp: 5
lifting:
  cranes:
    - {name: crane, pedestal: [0, 0, 0], tower_height: 30, boom_length: 15, luff: 0}
  wires:
    - name: main_wire
      crane: crane
      end_body: hook
      EA: 1.0e8
      damping_fraction: 0.02
      winch: {length: 20.1, min_length: 15, max_speed: 0.5, acceleration: 0.2}
  slings:
    - {name: sling_1, hook: hook, payload: payload, lift_point: [2, 2, 1.5], length: 6, EA: 2.0e7, damping_fraction: 0.02}
    - {name: sling_2, hook: hook, payload: payload, lift_point: [-2, 2, 1.5], length: 6, EA: 2.0e7, damping_fraction: 0.02}
    - {name: sling_3, hook: hook, payload: payload, lift_point: [-2, -2, 1.5], length: 6, EA: 2.0e7, damping_fraction: 0.02}
    - {name: sling_4, hook: hook, payload: payload, lift_point: [2, -2, 1.5], length: 6, EA: 2.0e7, damping_fraction: 0.02}
# settle for 5 s, lower at 0.5 m/s, stop once the payload's centre is 6 m down
operation:
  - {at: 5, winch: main_wire, speed: 0.5}
  - {when: "payload.z < -6", winch: main_wire, speed: 0}
criteria:
  - {name: no_slack, kind: no_event, event: slack}
  - {name: wire_tension, kind: max_channel, channel: main_wire.tension, limit: 1.5e6}
video:
  speed: 2
  overlay: [main_wire.tension, payload.slamming.fz, payload.z]
  cameras:
    - {name: side, position: [-15, -35, 8], target: [15, 0, 2], fov_deg: 50}
bodies:
  - name: hook
    mass_t: 5
    shapes: [{type: sphere, radius: 0.5}]
    position: [15, 0, 9.8]
    locked: [rx, ry, rz]
    colour: [0.2, 0.2, 0.2]
  - name: payload
    mass_t: 60
    radii_of_gyration: [1.6, 1.6, 1.6]
    shapes: [{type: box, size: [4, 4, 3]}]
    position: [15, 0, 3]
    colour: [0.95, 0.75, 0.15]
    hydro:
      panel_size: 0.5
      added_mass: {from: shape}
      morison:
        panels:
          - {name: vertical, normal: [0, 0, 1], area: 16, cd: 1.05, wet_ramp_height: 3}
          - {name: surge, normal: [1, 0, 0], area: 12, cd: 1.05, wet_ramp_height: 3}
          - {name: sway, normal: [0, 1, 0], area: 12, cd: 1.05, wet_ramp_height: 3}
      slamming: {cs: 5.15}
