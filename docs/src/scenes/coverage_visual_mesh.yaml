name: coverage_visual_mesh
description: Coverage - a body drawn from a mesh file, for the visual.file and visual.scale keys (docs/scene-keys.md)
# A ball resting in no water, drawn as the sphere mesh beside this file at half its size; a
# tenth of a second is all the reference needs of it.
simulation:
  dt: 0.01
  duration: 0.1
bodies:
  - name: ball
    mass: 100
    shapes: [{type: sphere, radius: 1}]
    visual: {kind: mesh, file: sphere_r2.stl, scale: 0.5}
