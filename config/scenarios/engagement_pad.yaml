# The engagement from a pad (issue 24 item 2; docs/FLIGHT.md "Pad, take-off
# and landing"): the carrier rests on the pad at the origin, motors idle; the
# ground cue designates an intruder 60 m out and 15 m up crossing at 2 m/s;
# the carrier takes off on the designation, flies out at its drag-limited top
# speed to 4 m under the designated track, hands over to the interceptor when
# its camera has the target, nets it (net physics: the target a 1 kg body that
# cuts its motors in the net), flies it home and lands on the pad (`landed`).
scenario:
  name: engagement_pad
  duration_s: 120.0
pilot:
  kind: interceptor
detector:
  kind: analytic
carrier:
  start: pad
pad:
  position: [0.0, 0.0, 0.0]
cue:
  enabled: true
  site: [-30.0, 0.0, 2.0]
target:
  path: linear
  speed_mps: 2.0
  start: absolute
  position: [60.0, 0.0, 15.0]
  theta_min_deg: 90.0
  theta_max_deg: 90.0
net:
  physics: true
  # A slippery pocket (net.friction 0.3, the default 0.8): the carried target
  # slides to the pocket's bottom instead of staying wedged off its centre,
  # whose torque (~0.15 m off: ~1.5 N m) left the rotors too little collective
  # on the way home (docs/FLIGHT.md "The way home"; tuning seeds 1000-1024 of
  # the cells v12, wind, random8, pn_v4: crashed 17 of 100 at 0.8, 4 at 0.3).
  friction: 0.3
mission:
  return: true
