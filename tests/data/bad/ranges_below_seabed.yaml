environment:
  water: {density: 1025, depth: 50}
bodies:
  - name: box
    mass_t: 10
    shapes: [{type: box, size: [2, 2, 2]}]
    position: [0, 0, -80]
