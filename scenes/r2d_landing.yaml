name: r2d_landing
description: R2d - the 120 t manifold landed on a soft seabed in 100 m of water - landing speed and impact force on the soil
# Seed 000 names the landing without numbers. The manifold hangs from the slewed-out crane of the
# 160.5 m vessel (parts/r2_*.yaml), its mud mat 5 m above the seabed (z = -100). From t = 5 s the
# winch lowers it at the landing speed, the action named lower (--set operation.lower.speed=0.5),
# and stops once the soil carries 200 kN. The soil is a bed of spring-dampers under the mud mat
# (couplings: bumper soil, a 3 x 3 grid over the 12 x 12 m base, pushing only). Every touch-down
# is a bumper_impact event with its impact_speed_m_s and peak_force_N; the channel soil.force
# and its maximum (summary section couplings) and the criteria landing_speed (minimum of
# manifold.vz) and landing_force check them.
# Assumed (not in the study): soft clay under a mud mat, 2e6 N/m^3 (K = 2.88e8 N/m over 144 m^2)
# and 1.7e4 N s/m^3 (c = 2.45e6 N s/m, 10 % of critical on m + A = 520 t); the seabed body, for
# the picture and Bullet contact, lies 0.3 m under the soil's surface (the soil never yields that
# far); landing at 0.3 m/s in a JONSWAP sea Hs 1.5 m, Tp 8 s abeam; the hook, wire and vessel
# as in r2c_deep_submergence but on the reeved R2 wire (EA 1e9 N).
simulation:
  dt: 0.01
  duration: 40
  seed: 1
output:
  interval: 0.05
environment:
  water: {density: 1025, depth: 100}
  waves: {type: jonswap, hs: 1.5, tp: 8, heading_deg: 90, components: 30}
  wave_ramp: 5
bodies:
  - include: parts/r2_vessel.yaml
    # ballasted upright with the submerged load out (as r2c_deep_submergence)
    cog: [0, -0.1056, -3.0]
    position: [0, 0, 0]
  - include: parts/r2_manifold.yaml
    position: [0, 23.783, -92]
  - name: hook
    mass_t: 15
    shapes: [{type: sphere, radius: 0.8}]
    # the slings stretched 0.035 m under the submerged manifold: 8.050 m over the lift points
    position: [0, 23.783, -80.95]
    locked: [rx, ry, rz]
    colour: [0.2, 0.2, 0.2]
  - name: seabed
    kind: static
    shapes: [{type: box, size: [200, 200, 2], position: [0, 0, -1]}]
    position: [0, 23.783, -100.3]
    colour: [0.45, 0.4, 0.3]
lifting:
  cranes:
    - {include: parts/r2_crane.yaml, slew_deg: 90}
  wires:
    - name: main_wire
      crane: crane
      end_body: hook
      EA: 1.0e9
      damping_fraction: 0.01
      # in equilibrium: 138.094 m from tip to hook less the 0.192 m stretch under 1,022.5 kN
      winch: {length: 137.902, min_length: 100, max_speed: 0.5, acceleration: 0.1}
  slings:
    - {name: sling_1, hook: hook, payload: manifold, lift_point: [5.7, 5.7, 3], length: 11.357, EA: 1.0e8, damping_fraction: 0.01}
    - {name: sling_2, hook: hook, payload: manifold, lift_point: [-5.7, 5.7, 3], length: 11.357, EA: 1.0e8, damping_fraction: 0.01}
    - {name: sling_3, hook: hook, payload: manifold, lift_point: [-5.7, -5.7, 3], length: 11.357, EA: 1.0e8, damping_fraction: 0.01}
    - {name: sling_4, hook: hook, payload: manifold, lift_point: [5.7, -5.7, 3], length: 11.357, EA: 1.0e8, damping_fraction: 0.01}
couplings:
  bumpers:
    - name: soil
      body_a: manifold
      grid: {center: [0, 0, -3], size: [12, 12], count: [3, 3]}
      surface: plane
      surface_point: [0, 0, -100]
      normal: [0, 0, 1]
      stiffness_per_area: 2.0e6
      damping_per_area: 1.7e4
operation:
  - {name: lower, at: 5, winch: main_wire, speed: 0.3}
  - {name: stop, when: "soil.force > 2.0e5", winch: main_wire, speed: 0}
contacts:
  all_pairs: false
  clearance_pairs: [[manifold, seabed]]
criteria:
  - {name: landing_speed, kind: min_channel, channel: manifold.vz, limit: -0.5}
  - {name: landing_force, kind: max_channel, channel: soil.force, limit: 5.0e6}
  - {name: wire_tension, kind: max_channel, channel: main_wire.tension, limit: 3.0e6}
video:
  speed: 1
  overlay: [soil.force, manifold.vz, main_wire.tension]
  cameras:
    - {name: seabed, position: [-35, -5, -93], target: [0, 23.783, -98], fov_deg: 50}
