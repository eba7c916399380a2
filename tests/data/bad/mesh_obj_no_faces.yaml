bodies:
  - name: box
    mass_t: 10
    shapes: [{type: mesh, file: meshes/no_faces.obj}]
    position: [0, 0, 5]
