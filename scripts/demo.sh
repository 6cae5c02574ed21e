#!/usr/bin/env bash
# README command 1: set up, build, and fly the demo (the embedded default
# scenario). Writes renders/demo-<seed>/ (summary.json, log.csv, videos).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
exec build/rmpcatch run --force "$@"
