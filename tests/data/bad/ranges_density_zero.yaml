environment:
  water: {density: 0}
