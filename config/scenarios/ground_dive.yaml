# Prevent ground crash on flat ground (thesis §4.1.4 / §4.2.3, Fig. 4.10
# right): the target dives towards the ground; a carrier following it 5 m
# away would fly into the ground without the prevent-ground-crash mode. Thesis
# result: no crash; the carrier entered the ground mode twice (back to follow
# in between, while the target kept descending); at the end it was so close
# to the target that it "caught" it by coincidence.
#
# Geometry (docs/SAFETY.md): carrier hovering at (0, 0, 10) m; the target starts
# 6 m straight above it and flies linearly along +x at 2 m/s, 30 deg below the
# horizontal (theta = 120 deg from +z: 1 m/s down, 1.7 m/s forward). SPEC's
# ground-dive floor: the path reflects (theta -> 180 - theta) 3 m above the
# ground, at ~13 s. The carrier reaches 2 m at ~9.5 s (ground mode), climbs,
# follows again, and re-enters the ground mode as the target keeps diving.
# When the target is 3 m up and the carrier ~2 m, the target is only ~1 m above
# the camera: it leaves the field of view and the flight usually ends "lost"
# (catching is disabled here, so the thesis's coincidental catch cannot end
# it). With planner.switches.prevent_ground_crash_enabled=false the carrier
# hits the ground at ~11.4 s.
scenario:
  name: ground_dive
  duration_s: 30.0
pilot:
  kind: rmp
scene:
  name: flat
target:
  path: linear
  speed_mps: 2.0
  start: absolute
  position: [0.0, 0.0, 16.0]
  phi_min_deg: 0.0
  phi_max_deg: 0.0
  theta_min_deg: 120.0
  theta_max_deg: 120.0
  floor_clearance_m: 3.0      # SPEC: the ground dive lowers the 8 m floor to 3 m
planner:
  switches:
    catching_enabled: false
    recover_distance_enabled: false
detector:
  kind: analytic
