# One of the two identical R3 heavy-lift vessels (seed 001 Table 1: LOA 238 m, B 65 m, depth
# moulded to main deck 21 m, design draught 9 m, displacement 154,500 t, COG (111.98, 0, 24.75) m,
# GM 11.83 m, Ixx 5.01e10, Iyy 5.27e11, Izz 5.19e11 kg m^2; Table 2: the nine DP thrusters).
# B: on the still waterline amidships, on the centreline, x forward, y to port.
#
# Reconciled (assumed): 238 x 65 x 9 m cannot displace 154,500 t even as a box (142,700 t at
# rho 1025), so the draught of 9 m is taken as the design (transit) draught and the vessel as
# ballasted down for the lift. The vessel's own mass is Table 1's 154,500 t with its inertias;
# with its half of the topside (15,000 t) this box hull floats at 169,500 / (1.025 * 238 * 65) =
# 10.689 m. With the topside's share acting at the arm tops 44 m above the keel (Table 1's depth
# D 44 m read as the height of the lifting arms' tops, assumed), KG of the loaded vessel is
# (154,500 * 24.75 + 15,000 * 44) / 169,500 = 26.45 m and the box gives KB + BM = 5.34 + 32.94 =
# 38.28 m: GM 11.83 m, the study's value. The COG's 111.98 m from the stern is taken at the box's
# centre of buoyancy (a box floats level only then; the real hull's LCB lies aft of midships
# like its LCG); its height 24.75 m above the keel is z = 14.06 m in B. The vessel is ballasted
# so that it floats upright under its arms 22.5 m off its centreline: its COG lies
# 15,000 * 22.5 / 154,500 = 2.18 m to the other side (set by the scene, the side differs).
name: vessel
mass_t: 154500
cog: [0, 0, 14.0605]
inertia: [5.01e10, 5.27e11, 5.19e11]
shapes: [{type: box, size: [238, 65, 21], position: [0, 0, -0.1895]}]
friction: 0.3
colour: [0.75, 0.3, 0.2]
# hydro: per vessel in the scene (each is one body of the coupled database of both hulls)
# seed 001 eq. 12-14: F = 0.5 rho C v^2 T Lpp, Mz = 0.5 rho C v^2 T Lpp^2 with T = 10.689 m and
# Lpp = 233.7 m (Table 5); the study does not publish its coefficients. Assumed for a wide,
# full hull in deep water (depth / draft 9.4): Cx = 0.07 cos(beta), Cy = 0.8 sin(beta), Cmz =
# 0.05 sin(2 beta) (the Munk moment turns the hull broadside to the flow)
current_loads:
  - name: hull
    point: [0, 0, -5.34]
    draft: 10.689
    length: 233.7
    table_deg:
      - [0, 0.07, 0.0, 0.0]
      - [30, 0.0606, 0.4, 0.0433]
      - [60, 0.035, 0.6928, 0.0433]
      - [90, 0.0, 0.8, 0.0]
      - [120, -0.035, 0.6928, -0.0433]
      - [150, -0.0606, 0.4, -0.0433]
      - [180, -0.07, 0.0, 0.0]
      - [210, -0.0606, -0.4, 0.0433]
      - [240, -0.035, -0.6928, 0.0433]
      - [270, 0.0, -0.8, 0.0]
      - [300, 0.035, -0.6928, -0.0433]
      - [330, 0.0606, -0.4, -0.0433]
# assumed: the hull's freeboard (10.3 m) and its deck structures and arm towers as 20 m of solid
# side over the length (A = 238 * 20 m^2) centred 15 m above the water; Cx = 0.16 cos(beta)
# (a 65 m wide front, Cd 0.6 on 65 x 20 m), Cy = 0.8 sin(beta), Cmz = 0.05 sin(2 beta)
wind_loads:
  - name: hull
    point: [0, 0, 15]
    area: 4760
    length: 238
    table_deg:
      - [0, 0.16, 0.0, 0.0]
      - [30, 0.1386, 0.4, 0.0433]
      - [60, 0.08, 0.6928, 0.0433]
      - [90, 0.0, 0.8, 0.0]
      - [120, -0.08, 0.6928, -0.0433]
      - [150, -0.1386, 0.4, -0.0433]
      - [180, -0.16, 0.0, 0.0]
      - [210, -0.1386, -0.4, 0.0433]
      - [240, -0.08, -0.6928, 0.0433]
      - [270, 0.0, -0.8, 0.0]
      - [300, 0.08, -0.6928, -0.0433]
      - [330, 0.1386, -0.4, -0.0433]
