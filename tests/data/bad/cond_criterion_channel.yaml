simulation: {dt: 0.01, duration: 2, statics: off}
bodies:
  - name: hook
    mass_t: 5
    shapes: [{type: sphere, radius: 0.5}]
    position: [15, 0, 9.8]
    locked: [rx, ry, rz]
  - name: payload
    mass_t: 60
    shapes: [{type: box, size: [4, 4, 3]}]
    position: [15, 0, 3]
lifting:
  cranes:
    - {name: crane, pedestal: [0, 0, 0], tower_height: 30, boom_length: 15, luff: 0}
  wires:
    - name: main_wire
      crane: crane
      end_body: hook
      EA: 1.0e8
      winch: {length: 20.1, min_length: 15, max_speed: 0.5, acceleration: 0.2}
  slings:
    - {name: sling_1, hook: hook, payload: payload, lift_point: [2, 2, 1.5], length: 6, EA: 2.0e7}
criteria:
  - {name: t, kind: max_channel, channel: main_wire.tensoin, limit: 1e6}
