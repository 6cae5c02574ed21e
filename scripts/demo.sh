#!/usr/bin/env bash
# README command 1: set up, build, and fly the demo (the embedded default
# scenario: catch a target on a linear 2 m/s path with rendered detections).
# Writes renders/demo-1/ (summary.json, log.csv, camera.mp4, chase.mp4); a later
# run goes to renders/demo-1.2/ and so on, never replacing earlier results.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
exec build/rmpcatch run --video "$@"
