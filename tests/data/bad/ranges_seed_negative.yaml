simulation:
  seed: -3
