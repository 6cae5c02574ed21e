# Capture with contact physics (issue 24; docs/DYNAMICS.md "Net physics"): the
# interceptor catches a 1 kg target on a linear path at 2 m/s in the field
# world; the target is a MuJoCo body that cuts its motors once it has met the
# net, the net a ring and a spring-damper pocket on the carrier. `caught` once
# the target has stayed in the pocket for net.hold_s; summary.json `net` holds
# the capture impulse, the carrier's altitude loss and peak tilt, the retention.
#   build/rmpcatch run config/scenarios/net_physics.yaml --out out/net_physics
scenario:
  name: net_physics
  seed: 1
  duration_s: 40.0
pilot:
  kind: interceptor
target:
  path: linear
  speed_mps: 2.0
  start: relative
  mass_kg: 1.0
  thrust_max_n: 25.0
  after_capture: cut
outcome:
  catch_rule: net
net:
  physics: true
  hold_s: 2.0
