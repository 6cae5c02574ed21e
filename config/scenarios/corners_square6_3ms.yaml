# A sharp-cornered scripted target path (issue 23; config/campaigns/sharp_corners.yaml):
# a 6 m square at 3 m/s (90° corners every 2 s, 4.2 m/s of velocity change each), 5 laps,
# 16 m up around the origin; it starts 6 m above the carrier (at 0, 0, 10) with
# 200 px of image error, flies to the first corner and then the laps (40 s),
# then holds at the last corner. A scripted path's velocity turns in one
# physics step at every corner (never acceleration-bounded: docs/CONFIG.md
# target.waypoints).
# rmpcatch run config/scenarios/corners_square6_3ms.yaml --out renders/corners_square6_3ms
scenario:
  name: corners_square6_3ms
  duration_s: 40.0
pilot:
  kind: interceptor
target:
  path: scripted
  speed_mps: 3.0                # the path's speed (a label here: each leg has its own)
  start: relative
  pixel_error_px: 200.0
  distance_min_m: 6.0
  distance_max_m: 6.0
  waypoints:
    - {position: [3.00, -3.00, 16.0], speed_mps: 3.0}
    - {position: [3.00, 3.00, 16.0], speed_mps: 3.0}
    - {position: [-3.00, 3.00, 16.0], speed_mps: 3.0}
    - {position: [-3.00, -3.00, 16.0], speed_mps: 3.0}
    - {position: [3.00, -3.00, 16.0], speed_mps: 3.0}
    - {position: [3.00, 3.00, 16.0], speed_mps: 3.0}
    - {position: [-3.00, 3.00, 16.0], speed_mps: 3.0}
    - {position: [-3.00, -3.00, 16.0], speed_mps: 3.0}
    - {position: [3.00, -3.00, 16.0], speed_mps: 3.0}
    - {position: [3.00, 3.00, 16.0], speed_mps: 3.0}
    - {position: [-3.00, 3.00, 16.0], speed_mps: 3.0}
    - {position: [-3.00, -3.00, 16.0], speed_mps: 3.0}
    - {position: [3.00, -3.00, 16.0], speed_mps: 3.0}
    - {position: [3.00, 3.00, 16.0], speed_mps: 3.0}
    - {position: [-3.00, 3.00, 16.0], speed_mps: 3.0}
    - {position: [-3.00, -3.00, 16.0], speed_mps: 3.0}
    - {position: [3.00, -3.00, 16.0], speed_mps: 3.0}
    - {position: [3.00, 3.00, 16.0], speed_mps: 3.0}
    - {position: [-3.00, 3.00, 16.0], speed_mps: 3.0}
    - {position: [-3.00, -3.00, 16.0], speed_mps: 3.0}
