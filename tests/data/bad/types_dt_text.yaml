simulation:
  dt: fast
