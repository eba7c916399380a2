# Coverage file for the `operability:` block of docs/src/study-keys.md: a share of the seeds and
# a count of seeds. Read by the block's own reader only.
operability:
  tp_s: [8]
  heading_deg: [0]
  hs_range_m: [0.5, 2.0]
  seeds: 3
  combine: {fraction: 0.8}
