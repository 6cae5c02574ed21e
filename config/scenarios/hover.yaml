# Hover at (0, 0, 10) m for 10 s (no target involvement).
scenario:
  name: hover
  duration_s: 10.0
pilot:
  kind: hover
carrier:
  start: [0.0, 0.0, 10.0]
target:
  path: stationary
  start: absolute
  position: [0.0, 0.0, 20.0]
planner:
  switches:
    catching_enabled: false
