environment:
  waves: {type: jonswap, hs: -2, tp: 8}
