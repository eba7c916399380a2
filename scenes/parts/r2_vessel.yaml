# The R2 crane vessel (seed 000 Table 2): 160.5 x 27.5 x 13.8 m, draft 9 m, 23,600 t. A box
# would displace 40,717 t, so the hull is a mesh (assets/r2/hull_160m.obj): wall-sided and
# flat-bottomed with a waterline half-breadth B/2 (1 - |2x/L|^1.38), block coefficient 0.580,
# which displaces exactly 23,600 t at 9 m. B is at the waterline, midships, x forward.
# KM = KB + BM = 4.5 + 4.14 = 8.64 m for this mesh. Every hydrodynamic key of this vessel is here.
name: vessel
# 23,600 t displacement less the manifold and hook it carries (135 t)
mass_t: 23465
# assumed: KG 6.0 m above the keel (GM 2.64 m), radii of gyration 0.35 B, 0.25 L, 0.25 L
cog: [0, 0, -3.0]
radii_of_gyration: [9.6, 40.1, 40.1]
shapes: [{type: mesh, file: ../../assets/r2/hull_160m.obj, scale: 1}]
# assumed: dynamic positioning holds station and heading (surge, sway and yaw held)
locked: [x, y, rz]
friction: 0.6
colour: [0.85, 0.3, 0.2]
hydro:
  # the panel method's database of the generator's ship hull of the same main dimensions and
  # block coefficient (assets/hydro/README.md: 160.5 x 27.5 m, draft 9 m, Cb 0.58, 1060 + 897
  # panels, 40 frequencies; its sections are rounder than this collision mesh's: KB 5.24 m):
  # radiation, excitation, linear hydrostatics
  database: {file: ../../assets/hydro/r2_ship.1}
  # assumed: viscous roll damping, 5 % of critical
  damping: {fraction_of_critical: [0, 0, 0, 0.05, 0, 0]}
