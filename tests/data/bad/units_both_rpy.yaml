bodies:
  - name: box
    mass_t: 10
    shapes: [{type: box, size: [2, 2, 2]}]
    position: [0, 0, 5]
    rpy: [0, 0, 1]
    rpy_deg: [0, 0, 57]
