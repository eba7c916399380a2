name: "never ends
simulation: {dt: 0.01}
