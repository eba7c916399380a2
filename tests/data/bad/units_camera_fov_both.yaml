bodies:
  - name: box
    mass_t: 10
    shapes: [{type: box, size: [2, 2, 2]}]
    position: [0, 0, 5]
video:
  cameras:
    - {name: c, position: [10, 0, 0], fov: 0.8, fov_deg: 45}
