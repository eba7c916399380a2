name: splash_drop
description: A 60 t subsea box dropped overboard from a barge in a JONSWAP sea - slamming, buoyancy, drag, landing (the default scene)
# Water 50 m deep, Hs 1.5 m, Tp 8 s from the side. The barge (the 80 x 10 x 5 m box of the
# public WAMIT database, 5 m draft) floats on its instantaneous wetted surface. The payload, a
# closed 4 x 4 x 3 m steel box of 60 t (displacement 49.2 t, so 10.8 t submerged weight), is
# released 3 m above the water beside the barge: it slams into the surface, crosses the splash
# zone with varying buoyancy, added mass and drag, sinks and lands on the seabed.
simulation:
  dt: 0.01
  duration: 30
  seed: 7
output:
  interval: 0.05
environment:
  gravity: 9.81
  water: {density: 1025, depth: 50}
  waves: {type: jonswap, hs: 1.5, tp: 8, gamma: 3.3, heading_deg: 90, components: 60}
  wave_ramp: 5
  wave_probes: [{name: probe_drop, position: [0, 12]}]
video:
  width: 1280
  height: 720
  frame_rate: 30
  speed: 2
  overlay: [payload.z, payload.slamming.fz, payload.submerged_volume]
  still_at_first_contact: true
  stills: [0.5, 1.2, 3]
  cameras:
    - name: overview
      position: [-32, 52, 10]
      target: [0, 10, -12]
      fov_deg: 55
    - name: payload
      kind: follow
      body: payload
      offset: [-18, 18, 6]
bodies:
  - name: seabed
    kind: static
    shapes: [{type: box, size: [300, 300, 2], position: [0, 0, -51]}]
    friction: 0.7
  - name: barge
    # 80 x 10 x 5 m at a 5 m draft: 1025 * 80 * 10 * 5 kg; 8 m deep hull, keel at z = -5
    mass: 4100000
    radii_of_gyration: [3.5, 23, 23]
    cog: [0, 0, -1]
    shapes: [{type: box, size: [80, 10, 8]}]
    position: [0, 0, -1]
    colour: [0.35, 0.4, 0.5]
    hydro:
      panel_size: 2
      damping: {fraction_of_critical: [0, 0, 0.1, 0.05, 0.1, 0]}
  - name: payload
    mass_t: 60
    radii_of_gyration: [1.6, 1.6, 1.6]
    shapes: [{type: box, size: [4, 4, 3]}]
    position: [0, 12, 4.5]
    colour: [0.95, 0.75, 0.15]
    hydro:
      panel_size: 0.5
      added_mass: {from: shape}
      morison:
        # drag of a block: flat faces across the flow (Cd of a cube about 1.05, DNV-RP-H103)
        panels:
          - {name: vertical, normal: [0, 0, 1], area: 16, cd: 1.05, wet_ramp_height: 3}
          - {name: surge, normal: [1, 0, 0], area: 12, cd: 1.05, wet_ramp_height: 3}
          - {name: sway, normal: [0, 1, 0], area: 12, cd: 1.05, wet_ramp_height: 3}
      slamming: {cs: 5.15}
