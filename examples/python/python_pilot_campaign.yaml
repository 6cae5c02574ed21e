# A Python pilot in a campaign (docs/PYTHON.md "Python pilots in campaigns"):
# examples/python/pn_pilot.py's PnPilot, given by its import path, beside the
# C++ PN baseline (pilot.kind pn) on the same seeds. The module is found on
# sys.path / PYTHONPATH, so examples/python must be on it:
#   PYTHONPATH=build/python:examples/python /usr/bin/python3 -m rmpcatch campaign \
#       examples/python/python_pilot_campaign.yaml --out /tmp/pypilot --jobs 2
# (examples/python/campaign_python_pilot.py does the same through rmpcatch.campaign).
# The rmpcatch executable refuses pilot.kind python: it hosts no interpreter.
name: python_pilot
description: >-
  examples/python/pn_pilot.py's PN pilot (pilot.kind python) beside the C++ PN
  baseline (pilot.kind pn) on catch_linear_2ms, analytic detector, 20 s, 4 seeds a cell.
scenario: ../../config/scenarios/catch_linear_2ms.yaml
seed: 2612
seeds_per_cell: 4
common_seeds: true
success: caught
set:
  scenario.duration_s: 20.0
  detector.kind: analytic
cells:
  - {name: python_pn, set: {pilot.kind: python, pilot.python: "pn_pilot:PnPilot"}}
  - {name: cpp_pn, set: {pilot.kind: pn}}
