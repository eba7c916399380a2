name: wave_probe
description: A wave probe in a JONSWAP sea and nothing else - its elevation scales exactly with Hs, for the operability tests
# The probe stands off the origin so that the heading changes what it sees. With the seed fixed,
# every component's amplitude is proportional to Hs and its phase does not change with it: the
# largest elevation at Hs is Hs times the largest at Hs = 1 m.
simulation: {dt: 0.05, duration: 20, seed: 1}
output: {interval: 0.05}
environment:
  waves: {type: jonswap, hs: 1, tp: 8, heading_deg: 90, components: 20}
  wave_probes: [{name: probe, position: [30, 10]}]
criteria:
  - {name: max_elevation, kind: max_channel, channel: probe.elevation, limit: 1.0}
