bodies:
  - name: box
    mass_t: 10
    shapes: [{type: box, size: [2, 0, 2]}]
    position: [0, 0, 5]
