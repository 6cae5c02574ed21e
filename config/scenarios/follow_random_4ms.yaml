# Follow a target on a random path at 4 m/s for 20 s with catching disabled
# (thesis §4.1.2); recover distance disabled as in the thesis. Initial image
# error 400 px (the campaign varies 200 / 400 / 600). Success = followed.
scenario:
  name: follow_random_4ms
  duration_s: 20.0
pilot:
  kind: rmp
target:
  path: random
  speed_mps: 4.0
  start: relative
  pixel_error_px: 400.0
planner:
  switches:
    catching_enabled: false
    recover_distance_enabled: false   # as in the thesis's follow runs
