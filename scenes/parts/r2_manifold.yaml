# The R2 subsea manifold (seed 000 Table 2): 12 x 12 x 6 m, 120 t, an open steel frame. Its
# envelope box is its contact shape; the water sees what is assumed below. B is the envelope's
# centre.
name: manifold
mass_t: 120
# assumed: radii of gyration of a hollow frame
radii_of_gyration: [4.2, 4.2, 5.0]
shapes: [{type: box, size: [12, 12, 6]}]
friction: 0.6
colour: [0.95, 0.75, 0.15]
hydro:
  # assumed displaced volume 30.0 m^3 (steel and closed piping): a 12 x 12 x 0.15 m base frame
  # and four 0.6 x 0.6 x 5.85 m corner legs; submerged it weighs 1025 * 30.0 * 9.81 = 301.9 kN
  # less in water (1,177 kN in air)
  buoyancy: mesh
  mesh: ../../assets/r2/manifold_displaced.obj
  # assumed: heave added mass of the 12 x 12 m mud mat, DNV-RP-H103 square plate (Ca 0.579 on
  # pi/4 12^2 12 m^3 = 805 t) reduced to 400 t for 30 % perforation; 120 t sideways
  added_mass:
    from: diagonal
    diagonal: [1.2e5, 1.2e5, 4.0e5, 4.9e6, 4.9e6, 1.0e6]
  # assumed: drag of the perforated mud mat (70 % solid, Cd 1.9 of a flat plate) and of the
  # frame's sides (50 % solid, Cd 1.2)
  morison:
    panels:
      - {name: vertical, normal: [0, 0, 1], area: 100.8, cd: 1.9, wet_ramp_height: 6}
      - {name: surge, normal: [1, 0, 0], area: 36, cd: 1.2, wet_ramp_height: 6}
      - {name: sway, normal: [0, 1, 0], area: 36, cd: 1.2, wet_ramp_height: 6}
  # assumed: slamming on the mud mat's solid area, the smooth-cylinder Cs (no flat-plate value)
  slamming: {cs: 5.15, area: 100.8}
