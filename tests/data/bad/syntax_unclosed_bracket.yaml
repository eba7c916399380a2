name: x
bodies: [{name: a, mass_t: 1
