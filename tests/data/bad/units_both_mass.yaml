bodies:
  - name: box
    mass_t: 10
    mass: 10000
    shapes: [{type: box, size: [2, 2, 2]}]
    position: [0, 0, 5]
