environment:
  waves: {type: jonswap, hz: 2, tp: 8}
