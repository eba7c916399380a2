# One R3 docking cone: it stops the module sliding across the top of its arm (seed 001 Fig. 4,
# "large stiffness" docking cones restricting the horizontal motion). The pin is the arm's
# contact point on the module; the cone's bottom is 2 m below it at rest on a vertical axis, so
# the pin stays inside over +-2 m of compensation stroke. Assumed: no play (bottom and mouth
# radius 0), 2e8 N/m, damped at 10 % of critical on an eighth of the module (5.5e6 N s/m; the
# study: 5-10 %).
axis: [0, 0, 1]
capture_length: 4
stiffness: 2.0e8
damping: 5.5e6
