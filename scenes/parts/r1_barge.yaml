# The R1 transport barge (seed 000 Table 1): 122.45 x 30.5 x 7.6 m. The study's 21,969 t at a
# 6 m draft would need a block coefficient of 0.956 (a box displaces 22,968 t at 6 m); this box
# hull keeps the stated displacement, jacket included, and floats at the draft it gives:
# 21,969 / (1.025 * 122.45 * 30.5) = 5.739 m (deck 1.861 m above the water). The barge's own
# mass is 21,969 - 1,000 = 20,969 t. B is at the waterline on the centreline, midships. Every
# hydrodynamic key of this vessel is here.
name: barge
mass_t: 20969
# assumed: KG 4 m above the keel, radii of gyration 0.35 B, 0.25 L, 0.26 L
cog: [0, 0, -1.739]
radii_of_gyration: [10.7, 30.6, 31.8]
shapes: [{type: box, size: [122.45, 30.5, 7.6], position: [0, 0, -1.939]}]
# assumed: moored alongside, so surge, sway and yaw are held
locked: [x, y, rz]
friction: 0.6
colour: [0.35, 0.4, 0.5]
hydro:
  # the panel method's database of this hull (assets/hydro/README.md: box 122.45 x 30.5 m at
  # 5.739 m draft, 720 + 495 panels, 40 frequencies): radiation (state-space fit), excitation,
  # linear hydrostatics
  database: {file: ../../assets/hydro/r1_barge.1}
  # assumed: viscous roll damping, 5 % of critical (potential flow gives a barge little)
  damping: {fraction_of_critical: [0, 0, 0, 0.05, 0, 0]}
