#!/usr/bin/env bash
# The main job on the shipped default scenario (the paper's CorridorH). Arguments go to
# `actmap run` after the scenario, e.g. `scripts/run.sh --strategy bc`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
exec .venv/bin/actmap run data/scenarios/corridor-high.yaml --out out/corridor-high "$@"
