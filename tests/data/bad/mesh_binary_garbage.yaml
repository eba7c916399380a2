bodies:
  - name: box
    mass_t: 10
    shapes: [{type: mesh, file: meshes/garbage.stl}]
    position: [0, 0, 5]
