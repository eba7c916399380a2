name: r2c_deep_submergence
description: R2c - the 120 t manifold hanging 950 m down on a 994 m wire, driven by the crane tip near its vertical resonance - heave amplification
# Seed 000 names deep submergence without numbers. The manifold hangs from the slewed-out crane
# of the 160.5 m vessel (parts/r2_*.yaml) with its centre at z = -950 in 1,200 m of water; the
# vessel heaves, rolls and pitches in regular beam waves and moves the crane tip. The wire's
# elasticity and the manifold's mass and added mass make a vertical spring-mass system:
#   k = 1 / (L/EA + 1/k0) = 1 / (994.01 / 5e8 + 1 / 2e7) = 4.907e5 N/m,
#   m + A = 15 t hook + 120 t + 400 t heave added mass = 535 t,
#   T0 = 2 pi sqrt((m + A) / k) = 6.56 s,
# and the wave period (--set environment.waves.period=...) is set near it. The heave
# amplification is the ratio of the standard deviations of manifold.z and crane.tip_z in the
# summary (the test takes it over the steady state); drag on the mud mat limits it.
# Assumed (not in the study): a single-fall deep-water wire of EA 5e8 N; its own weight and drag
# are not modelled, nor the hook's buoyancy and drag; waves 1 m high abeam (2 m make the wire go
# slack at resonance); the vessel ballasted to float upright with the submerged load out (cog
# 0.106 m towards -y: 23,465 t x 0.106 m = 1,022 kN / g x 23.78 m).
simulation:
  dt: 0.01
  duration: 150
  seed: 1
output:
  interval: 0.1
environment:
  water: {density: 1025, depth: 1200}
  waves: {type: regular, height: 1, period: 6.6, heading_deg: 90}
  wave_ramp: 10
bodies:
  - include: parts/r2_vessel.yaml
    cog: [0, -0.1056, -3.0]
    position: [0, 0, 0]
  - include: parts/r2_manifold.yaml
    position: [0, 23.783, -950]
  - name: hook
    mass_t: 15
    shapes: [{type: sphere, radius: 0.8}]
    # the slings stretched 0.035 m under the submerged manifold: 8.050 m over the lift points
    position: [0, 23.783, -938.95]
    locked: [rx, ry, rz]
    colour: [0.2, 0.2, 0.2]
lifting:
  cranes:
    - {include: parts/r2_crane.yaml, slew_deg: 90}
  wires:
    - name: main_wire
      crane: crane
      end_body: hook
      EA: 5.0e8
      damping_fraction: 0.01
      # in equilibrium: 996.09 m from tip to hook less the 2.084 m stretch under 1,022.5 kN
      winch: {length: 994.01, min_length: 980, max_speed: 0.5, acceleration: 0.1}
  slings:
    - {name: sling_1, hook: hook, payload: manifold, lift_point: [5.7, 5.7, 3], length: 11.357, EA: 1.0e8, damping_fraction: 0.01}
    - {name: sling_2, hook: hook, payload: manifold, lift_point: [-5.7, 5.7, 3], length: 11.357, EA: 1.0e8, damping_fraction: 0.01}
    - {name: sling_3, hook: hook, payload: manifold, lift_point: [-5.7, -5.7, 3], length: 11.357, EA: 1.0e8, damping_fraction: 0.01}
    - {name: sling_4, hook: hook, payload: manifold, lift_point: [5.7, -5.7, 3], length: 11.357, EA: 1.0e8, damping_fraction: 0.01}
contacts:
  all_pairs: false
criteria:
  - {name: no_slack, kind: no_event, event: slack}
  - {name: wire_tension, kind: max_channel, channel: main_wire.tension, limit: 3.0e6}
video:
  speed: 4
  overlay: [main_wire.tension, manifold.z, crane.tip_z]
  cameras:
    - {name: follow, kind: follow, body: manifold, offset: [-40, 30, 10], fov_deg: 50}
