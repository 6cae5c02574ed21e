# Catch a stationary target (thesis §4.1.3, SPEC "The experiments"): full
# pipeline from a hover at (0, 0, 10); target at U[5, 15] m with a 200 px
# initial image error (the thesis gives no initial error for the catch runs;
# 200 px is the smallest of its follow experiments). Success: caught within 40 s.
scenario:
  name: catch_stationary
  duration_s: 40.0
pilot:
  kind: rmp
target:
  path: stationary
  speed_mps: 0.0
  start: relative
  pixel_error_px: 200.0
