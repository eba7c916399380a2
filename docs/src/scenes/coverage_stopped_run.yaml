name: coverage_stopped_run
description: Coverage - a run the health check stops, for the reason field of summary.json (docs/outputs.md)
# A stone dropped with a speed limit of 1 m/s: the health check stops the run after 0.1 s and
# summary.json says why.
simulation:
  dt: 0.01
  duration: 2
  health: {max_speed: 1}
bodies:
  - name: stone
    mass: 100
    shapes: [{type: sphere, radius: 0.2}]
    position: [0, 0, 10]
