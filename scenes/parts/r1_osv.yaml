# The R1 crane vessel (OSV, seed 000 Table 1): an 83 x 44 x 6.4 m box hull at a 4 m draft,
# displacement 1.025 * 83 * 44 * 4 = 14,973 t (crane included). B is at the waterline on the
# centreline, midships. Every hydrodynamic key of this vessel is here.
name: osv
mass_t: 14973
# assumed: KG 8 m above the keel (heavy crane on deck), radii of gyration 0.35 B, 0.25 L, 0.26 L
cog: [0, 0, 4.0]
radii_of_gyration: [15.4, 20.75, 21.6]
shapes: [{type: box, size: [83, 44, 6.4], position: [0, 0, -0.8]}]
# drawn as a full-bodied hull in that box (the video only; the physics keeps the box)
visual: {kind: ship, draft: 4, block_coefficient: 0.9}
# assumed: dynamic positioning holds station and heading, and the ballast system keeps her upright
# while the load comes on (no ballast model yet), so surge, sway, roll and yaw are held
locked: [x, y, rx, rz]
colour: [0.85, 0.3, 0.2]
hydro:
  # the panel method's database of this hull (assets/hydro/README.md: box 83 x 44 m at 4 m draft,
  # 820 + 665 panels, 40 frequencies): radiation (state-space fit of the Cummins kernel),
  # excitation of every wave component, linear hydrostatics
  database: {file: ../../assets/hydro/r1_crane_vessel.1}
