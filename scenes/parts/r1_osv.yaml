# The R1 crane vessel (OSV, seed 000 Table 1): an 83 x 44 x 6.4 m box hull at a 4 m draft,
# displacement 1.025 * 83 * 44 * 4 = 14,973 t (crane included). B is at the waterline on the
# centreline, midships. Every hydrodynamic key of this vessel is here.
name: osv
mass_t: 14973
# assumed: KG 8 m above the keel (heavy crane on deck), radii of gyration 0.35 B, 0.25 L, 0.26 L
cog: [0, 0, 4.0]
radii_of_gyration: [15.4, 20.75, 21.6]
shapes: [{type: box, size: [83, 44, 6.4], position: [0, 0, -0.8]}]
# assumed: dynamic positioning holds station and heading, and the ballast system keeps her upright
# while the load comes on (no ballast model yet), so surge, sway, roll and yaw are held
locked: [x, y, rx, rz]
colour: [0.85, 0.3, 0.2]
hydro:
  buoyancy: mesh
  froude_krylov: true
  # 16 m panels: a sixth of the 100 m wave length at Tp 8 s for the incident-wave pressure
  # (coarse for the short waves of the spectrum's tail, which hardly move these hulls), chosen so
  # that the lift runs at 50x real time
  panel_size: 16
  # assumed: heave and pitch radiation damping as 10 % of critical (no database yet)
  damping: {fraction_of_critical: [0, 0, 0.1, 0, 0.1, 0]}
