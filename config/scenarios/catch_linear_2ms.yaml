# Catch a target on a linear path at 2 m/s (thesis §4.1.3): full pipeline;
# start at U[5, 15] m, 200 px initial image error; success = caught within 40 s.
scenario:
  name: catch_linear_2ms
  duration_s: 40.0
pilot:
  kind: rmp
target:
  path: linear
  speed_mps: 2.0
  start: relative
  pixel_error_px: 200.0
