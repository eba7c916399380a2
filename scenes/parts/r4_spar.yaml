# The R4 spar foundation (seed 002 Table 1): 14 m waterline diameter, 9.5 m at the top, draft 70
# m, displacement 11,045 t, VCB -35 m, VCG -51.8 m, B at the waterline on its axis. Moored by
# scenes/r4_turbine_mating.yaml's three catenary lines, which hang 3 x 535.7 kN (163.8 t) on its
# keel: its own mass is the displacement less that.
name: spar
mass_t: 10881.2
cog: [0, 0, -51.8]
# assumed: a long ballasted cylinder, pitch and roll radius of gyration 22 m, yaw 5 m
radii_of_gyration: [22, 22, 5]
# assumed: wall-sided up to z = 12 (so the 8.3 m of sinkage under the turbine stays on the 14 m
# waterplane), then the 9.5 m top column up to z = 21.15, so the bumpers meet after 3.6 m of wire,
# as in seed 002 Table 6 (WS1). Radius 7.0226 m: the 32-sided hull polygon has the 14 m circle's area.
shapes:
  - {type: cylinder, radius: 7.0226, length: 82, position: [0, 0, -29]}
  - {type: cylinder, radius: 4.75, length: 9.15, position: [0, 0, 16.575]}
colour: [0.95, 0.85, 0.3]
hydro:
  buoyancy: mesh
  froude_krylov: true
  # the wetted surface: a 16-sided prism up to z = 12 with the 14 m circle's area, rings at -70,
  # -50, -32, -18, -8, 0, 6, 12 (the 32-sided shape mesh costs three times as much in waves)
  mesh: ../../assets/hydro/r4_spar_hull.obj
  # Morison drag with Cd 0.9 (seed 002 eq. 1) along the hull; its added mass is the database's
  morison:
    strips:
      - {name: hull, from: [0, 0, -70], to: [0, 0, 12], diameter: 14, cd: 0.9, ca: 0.0, segments: 16}
  # radiation and diffraction from the coupled database with the catamaran (its body 1)
  database:
    file: ../../assets/hydro/r4_coupled.1
    body: 1
    hydrostatics: none
    excitation: diffraction
    radiation: convolution
    memory: 60
  # assumed: viscous heave, roll and pitch damping 2 % of critical (a spar radiates little)
  damping: {fraction_of_critical: [0, 0, 0.02, 0.02, 0.02, 0]}
