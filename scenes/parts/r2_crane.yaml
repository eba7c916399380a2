# The R2 vessel's crane (seed 000 Table 2): 24 m tower, 37 m boom, 1,800 t capacity. Assumed:
# pedestal on deck (z = 4.8) midships on the centreline, boom luffed to 50 deg (reach
# 23.78 m, tip z = 57.14 m); crane flexibility
# k0 = 2e7 N/m; slewing limited to 5 deg/s and 0.5 deg/s^2.
name: crane
vessel: vessel
pedestal: [0, 0, 4.8]
tower_height: 24
boom_length: 37
luff_deg: 50
k0: 2.0e7
max_slew_rate: 0.08727
max_slew_acceleration: 0.008727
