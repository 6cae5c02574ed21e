# Recover mode (thesis §4.1.4 / §4.2.3, Fig. 4.11): a target flying linearly
# at 4 m/s along +x with a large initial pixel error, so that only the u image
# coordinate matters. The target runs towards the image edge, the planner
# switches follow -> recover in the outer fifth (|u| > 819 px, zero roll/pitch),
# recover brings u back inside the inner three fifths (|u| < 614 px) and
# switches back to follow; slowing down then pitches the carrier away and the
# real-camera u peaks (thesis: "the peak in u"), then follow settles.
#
# Geometry (docs/SAFETY.md): carrier hovering at (0, 0, 10) m; the target starts
# 10 m higher and 5.7 m ahead in +x, i.e. u = 650 px (v = 0) at 11.5 m, and
# flies level. The outer fifth is reached at ~0.5 s, follow is back at ~2.2 s.
# Recover mode's doubled z column of J_uv trades altitude for image error: the
# carrier loses ~5 m of height (a start with u >= 750 px makes it dive into
# the ground: docs/SAFETY.md). Catching and recover distance are disabled.
scenario:
  name: recover
  duration_s: 20.0
pilot:
  kind: rmp
target:
  path: linear
  speed_mps: 4.0
  start: absolute
  position: [5.7, 0.0, 20.0]
  phi_min_deg: 0.0
  phi_max_deg: 0.0
  theta_min_deg: 90.0
  theta_max_deg: 90.0
world:
  profile: thesis            # the thesis planner in the thesis's world (docs/SAFETY.md)
planner:
  profile: thesis            # this scenario shows a mode of the thesis planner (docs/SAFETY.md)
  switches:
    catching_enabled: false
    recover_distance_enabled: false
detector:
  kind: analytic
