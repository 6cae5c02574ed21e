# A sharp-cornered scripted target path (issue 23; config/campaigns/sharp_corners.yaml):
# an 8 m equilateral triangle at 4 m/s (120° corners every 2 s, 6.9 m/s each), 7 laps,
# 16 m up around the origin; it starts 6 m above the carrier (at 0, 0, 10) with
# 200 px of image error, flies to the first corner and then the laps (40 s),
# then holds at the last corner. A scripted path's velocity turns in one
# physics step at every corner (never acceleration-bounded: docs/CONFIG.md
# target.waypoints).
# rmpcatch run config/scenarios/corners_triangle8_4ms.yaml --out renders/corners_triangle8_4ms
scenario:
  name: corners_triangle8_4ms
  duration_s: 40.0
pilot:
  kind: interceptor
target:
  path: scripted
  speed_mps: 4.0                # the path's speed (a label here: each leg has its own)
  start: relative
  pixel_error_px: 200.0
  distance_min_m: 6.0
  distance_max_m: 6.0
  waypoints:
    - {position: [0.00, 4.62, 16.0], speed_mps: 4.0}
    - {position: [-4.00, -2.31, 16.0], speed_mps: 4.0}
    - {position: [4.00, -2.31, 16.0], speed_mps: 4.0}
    - {position: [0.00, 4.62, 16.0], speed_mps: 4.0}
    - {position: [-4.00, -2.31, 16.0], speed_mps: 4.0}
    - {position: [4.00, -2.31, 16.0], speed_mps: 4.0}
    - {position: [0.00, 4.62, 16.0], speed_mps: 4.0}
    - {position: [-4.00, -2.31, 16.0], speed_mps: 4.0}
    - {position: [4.00, -2.31, 16.0], speed_mps: 4.0}
    - {position: [0.00, 4.62, 16.0], speed_mps: 4.0}
    - {position: [-4.00, -2.31, 16.0], speed_mps: 4.0}
    - {position: [4.00, -2.31, 16.0], speed_mps: 4.0}
    - {position: [0.00, 4.62, 16.0], speed_mps: 4.0}
    - {position: [-4.00, -2.31, 16.0], speed_mps: 4.0}
    - {position: [4.00, -2.31, 16.0], speed_mps: 4.0}
    - {position: [0.00, 4.62, 16.0], speed_mps: 4.0}
    - {position: [-4.00, -2.31, 16.0], speed_mps: 4.0}
    - {position: [4.00, -2.31, 16.0], speed_mps: 4.0}
    - {position: [0.00, 4.62, 16.0], speed_mps: 4.0}
    - {position: [-4.00, -2.31, 16.0], speed_mps: 4.0}
    - {position: [4.00, -2.31, 16.0], speed_mps: 4.0}
