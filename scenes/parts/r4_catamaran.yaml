# The R4 installation vessel (seed 002 Table 1): a catamaran 144 m long, 60 m wide, 38 m between
# the demihulls at the waterline, draft 8 m, 18,503 t with the three turbine assemblies on board,
# VCG 28.6 m, reference point B at (64, 0, 0) on the centreline at the waterline, midships, bow
# towards +x: the stern is at x = -8 and the spar floats in the 38 m slot between the hulls.
# Every hydrodynamic key of this vessel is here.
name: catamaran
# the 18,503 t displacement holds the lifted assembly (1,302 t) and the hook (150 t) too (the
# database check warns that this mass is 8 % below rho V: the rest hangs on the crane)
mass_t: 17051
# VCG 28.6 m read as above the keel (z = 20.6, the turbines on deck raise it); assumed: ballasted
# to even keel with the 1,452 t hanging 64 m aft of midships (x = 1452 * 64 / 17051 = 5.450)
cog: [5.450, 0, 20.6]
# assumed: radii of gyration 24 m (the hulls at +-22.9 m), 38 m (0.26 L), 44 m (0.3 L)
radii_of_gyration: [24, 38, 44]
# assumed: wall-sided box demihulls 144 x 7.835 m (the width that displaces 18,503 t at 8 m),
# 14 m deep, inner sides 38 m apart; GMt from these boxes is 41.7 m, not the study's 66.4 m (the
# real hulls, wider and finer, have more waterplane inertia: a roll difference, the load is
# lowered on the centreline)
shapes:
  - {type: box, size: [144, 7.835, 14], position: [0, 22.9175, -1]}
  - {type: box, size: [144, 7.835, 14], position: [0, -22.9175, -1]}
colour: [0.85, 0.3, 0.2]
hydro:
  buoyancy: mesh
  froude_krylov: true
  # 16 m panels: a sixth of the 156 m wave length at Tp 10 s, chosen for 50x real time (coarse
  # for the short waves of the spectrum's tail, which hardly move this 18,500 t hull)
  panel_size: 16
  # radiation (added mass, memory) and diffraction from the coupled panel-method database of the
  # catamaran and the spar (assets/hydro/README.md), whose hull is the real one (11 m demihulls,
  # Cb 0.712, GMt 63.9 m); the nonlinear buoyancy and Froude-Krylov stay on the boxes' mesh.
  # Both bodies' modes are about the scene's origin, 64 m aft of B.
  database:
    file: ../../assets/hydro/r4_coupled.1
    body: 0
    origin: [-64, 0, 0]
    hydrostatics: none
    excitation: diffraction
    radiation: convolution
    memory: 60
  # assumed: viscous roll damping 5 % of critical (seed 002: linear roll damping, not given)
  damping: {fraction_of_critical: [0, 0, 0, 0.05, 0, 0]}
