bodies:
  box: {mass_t: 1}
