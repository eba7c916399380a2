environment:
  water: {density: 1025, depth: 50}
bodies:
  - name: barge
    mass_t: 1000
    shapes: [{type: box, size: [20, 10, 4]}]
    hydro:
      database:
        file: db/bad_hst.1
