name: tiny_drop
description: A box dropped onto a fixed floor - a fraction of a second, for the study tests
simulation:
  dt: 0.01
  duration: 0.5
  seed: 1
output:
  interval: 0.05
environment:
  gravity: 9.81
bodies:
  - name: floor
    kind: static
    shapes: [{type: box, size: [20, 20, 1], position: [0, 0, -0.5]}]
  - name: box
    mass: 1000
    shapes: [{type: box, size: [1, 1, 1]}]
    position: [0, 0, 2]
criteria:
  - {name: stays_up, kind: min_channel, channel: box.z, limit: 0.4}
