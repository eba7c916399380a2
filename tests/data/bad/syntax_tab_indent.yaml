simulation:
	dt: 0.01
