# Recover distance mode (thesis §4.1.4 / §4.2.3, Fig. 4.12): a target flying
# linearly at 4 m/s steeply upwards. Follow mode cannot keep up (its distance
# damper, with the target held still, limits the closing speed to about
# f_max / beta_d = 8 / 2.7 = 3 m/s), so the distance grows; above 17 m the
# planner switches to recover distance (beta_d halved, a_d 2, no image z pull),
# the distance falls fast, and below 12 m it is back in follow, where the
# distance grows again. Thesis: 5 m less within 3 s.
#
# Geometry (docs/SAFETY.md): carrier hovering at (0, 0, 10) m; the target starts
# 10 m straight above it and climbs along +x at 15 deg from vertical (3.9 m/s
# up, 1 m/s forward), so the distance reaches 17 m after ~5 s and the mode
# cycles two or three times in 20 s. The distance estimate is noisy at 15 m
# (size-based noise, std ~1.4 m), so the switches happen at true distances of
# 15-17 m and 11-14 m. With planner.switches.recover_distance_enabled=false
# the distance just grows (~23 m at 20 s). Catching is disabled.
scenario:
  name: recover_distance
  duration_s: 20.0
pilot:
  kind: rmp
target:
  path: linear
  speed_mps: 4.0
  start: absolute
  position: [0.0, 0.0, 20.0]
  phi_min_deg: 0.0
  phi_max_deg: 0.0
  theta_min_deg: 15.0
  theta_max_deg: 15.0
world:
  profile: thesis            # the thesis planner in the thesis's world (docs/SAFETY.md)
planner:
  profile: thesis            # this scenario shows a mode of the thesis planner (docs/SAFETY.md)
  switches:
    catching_enabled: false
    recover_distance_enabled: true
detector:
  kind: analytic
