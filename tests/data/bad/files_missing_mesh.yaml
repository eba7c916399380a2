bodies:
  - name: box
    mass_t: 10
    shapes: [{type: mesh, file: meshes/nowhere.stl}]
    position: [0, 0, 5]
