name: x
simulation: *settings
