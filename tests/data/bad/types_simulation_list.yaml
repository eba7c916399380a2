simulation: [0.01, 10]
