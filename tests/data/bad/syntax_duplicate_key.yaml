simulation:
  dt: 0.01
  dt: 0.02
