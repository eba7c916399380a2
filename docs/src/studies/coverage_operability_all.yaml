# Coverage file for the `operability:` block of docs/src/study-keys.md: every seed must pass.
# Read by the block's own reader only.
operability:
  tp_s: [8]
  heading_deg: [0]
  hs_range_m: [0.5, 2.0]
  combine: all
