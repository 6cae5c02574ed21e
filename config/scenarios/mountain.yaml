# Prevent ground crash over a mountain (thesis §4.1.4 / §4.2.3, Fig. 4.10
# left): the target flies level over a hill at a small clearance; a carrier
# following it 5 m below would fly into the hill without the prevent-ground-
# crash mode. Thesis result: no crash, the carrier passes the top with a
# minimum altitude above 1 m, then switches back to follow.
#
# Geometry (docs/SAFETY.md): carrier hovering at (0, 0, 10) m; the target starts
# 5 m straight above it (no initial pixel error) and flies level along +x at
# 2 m/s at z = 15 m, over a Gaussian hill of 10 m (sigma 10 m) centred at
# x = 25 m: 5 m above the summit, i.e. exactly the follow distance, so the
# following carrier's own height meets the summit. The flank is steep enough
# (max slope 0.6) that the ground mode, which sees only the altitude straight
# below, has to climb fast. With
# planner.switches.prevent_ground_crash_enabled=false the carrier hits the
# hill at ~11.5 s. Catching is disabled so that only the safety logic acts.
scenario:
  name: mountain
  duration_s: 30.0
pilot:
  kind: rmp
scene:
  name: mountain
  terrain:
    type: hill
    peak_height_m: 10.0
    sigma_m: 10.0
    center_x_m: 25.0
    center_y_m: 0.0
target:
  path: scripted
  speed_mps: 2.0              # picks the planner's Table 3.1 column (2 m/s)
  start: absolute
  position: [0.0, 0.0, 15.0]
  waypoints:
    - {position: [50.0, 0.0, 15.0], speed_mps: 2.0}
planner:
  switches:
    catching_enabled: false
    recover_distance_enabled: false
detector:
  kind: analytic
