# A waypoint mission: a 10 m square at 10 m with a climb, flown at 3 m/s mean
# leg speed (minimum-jerk legs), holding 1 s at each corner.
scenario:
  name: waypoints
  duration_s: 40.0
pilot:
  kind: waypoints
carrier:
  start: [0.0, 0.0, 10.0]
  cruise_speed_mps: 3.0
  hold_s: 1.0
  waypoints:
    - [10.0, 0.0, 10.0]
    - [10.0, 10.0, 14.0]
    - [0.0, 10.0, 14.0]
    - [0.0, 0.0, 10.0]
target:
  path: stationary
  start: absolute
  position: [0.0, 0.0, 30.0]
planner:
  switches:
    catching_enabled: false
