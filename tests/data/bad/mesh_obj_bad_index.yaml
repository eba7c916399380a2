bodies:
  - name: box
    mass_t: 10
    shapes: [{type: mesh, file: meshes/bad_index.obj}]
    position: [0, 0, 5]
