# The Slurm test's campaign (tests/slurm/test_slurm_campaign.py): 2 cells x 40
# seeds of 20 s follow flights with the analytic detector (80 flights of about
# 0.1 s each), flown as 4 shards of 20 flights: long enough that the test can
# stop a shard between its first and its last row.
name: slurm_test
description: "Two follow cells (linear, random at 2 m/s) x 40 seeds, 20 s, analytic detector: the Slurm test."
scenario: ../../config/scenarios/follow_linear_2ms.yaml
seed: 27
seeds_per_cell: 40
success: followed
set:
  planner.profile: thesis
  world.profile: thesis
  scenario.duration_s: 20.0
  detector.kind: analytic
axes:
  target.path: [linear, random]
