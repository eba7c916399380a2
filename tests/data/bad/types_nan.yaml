simulation:
  dt: .nan
