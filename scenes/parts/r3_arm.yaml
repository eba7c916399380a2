# One R3 lifting arm (LAS1..8): the keys every arm shares; the scene gives its name, vessel,
# top and contact point. The study models the arm's passive vertical compensation as a user
# curve (its values are not published) and a lateral compensation spring, with no moment at
# the contact. Assumed: a gas-spring curve of compression [m] against force [N]: a stiff first
# 0.1 m (1.5e8 N/m) that takes 1.5e7 N, then the compensation stroke at 5.45e7 N/m, where the
# static 3,750 t (3.679e7 N) sits at 0.5 m, and stiffening at the end of the 1 m stroke
# (1.2e8 N/m). The stroke stiffness keeps the topside's rocking on its arms (an inverted
# pendulum: the COG 18.3 m above the contacts, which lie only +-15 m apart along the vessels)
# at a period of about 4 s, below the wave periods of Tables 3 and 4 (at a quarter of this
# stiffness it rocks at 9 s, near resonance). Damping 5 % of critical on 3,750 t at 5.45e7 N/m;
# lateral spring 5e6 N/m beside the docking cone, which holds the module.
curve: [[0, 0], [0.1, 1.5e7], [0.5, 3.67875e7], [1.0, 6.4e7], [1.3, 1.0e8]]
damping: 1.43e6
lateral_stiffness: 5.0e6
