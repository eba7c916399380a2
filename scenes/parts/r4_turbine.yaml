# The R4 lifted assembly (seed 002 Table 1): tower, nacelle and rotor of the DTU 10 MW turbine,
# rotor 228 t, nacelle 446 t, tower 628 t, hub 119 m above the tower base, rotor 178.3 m. B at the
# centre of the bottom flange (the study's reference point), the rotor facing wind towards +x.
# It stays in air: no hydro.
name: turbine
mass_t: 1302
# tower (the 8.3 m to 5.5 m cone's shell centroid at 53.9 m) with nacelle and rotor at the hub
cog: [0, 0, 87.6]
# assumed, from the parts: tower shell, nacelle and rotor masses at their heights
radii_of_gyration: [45, 43, 16]
shapes:
  - {type: cylinder, radius: 3.45, length: 115.63, position: [0, 0, 57.815]}
  - {type: box, size: [20, 8, 8], position: [3, 0, 119]}
  - {type: cylinder, radius: 89.15, length: 3.8, position: [-7.1, 0, 119], rpy_deg: [0, 90, 0]}
colour: [0.92, 0.92, 0.95]
wind_loads:
  - {preset: turbine, tower_base: [0, 0, 0]}
