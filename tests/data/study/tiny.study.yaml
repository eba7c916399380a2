name: tiny
description: Drop heights and masses of the tiny box, two seeds
scene: tiny_drop.yaml
set:
  simulation.duration: 0.4
axes:
  - name: height
    key: bodies.box.position
    values: [[0, 0, 1], [0, 0, 2]]
  - name: mass
    key: bodies.box.mass
    range: {from: 500, to: 1500, step: 1000}
derived:
  - name: weight
    value: mass * 9.81
seeds: [1, 2]
collect:
  top_z: channels.box.z.max
  bottom_z: channels.box.z.min
tables:
  - {name: bottom, metrics: [bottom_z], rows: mass, columns: statistic}
