simulation:
  dt: 0.01
output:
  interval: 0.015
