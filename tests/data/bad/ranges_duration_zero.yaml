simulation:
  duration: 0
