environment:
  gravity: -9.81
