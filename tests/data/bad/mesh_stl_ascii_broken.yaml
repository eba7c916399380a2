bodies:
  - name: box
    mass_t: 10
    shapes: [{type: mesh, file: meshes/broken.stl}]
    position: [0, 0, 5]
