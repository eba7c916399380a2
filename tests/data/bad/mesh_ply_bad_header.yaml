bodies:
  - name: box
    mass_t: 10
    shapes: [{type: mesh, file: meshes/header_hang.ply}]
    position: [0, 0, 5]
