bodies:
  - name: box
    mass_t: 10
    shapes: [{type: cone, radius: 1}]
    position: [0, 0, 5]
