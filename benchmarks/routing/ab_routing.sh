#!/bin/bash
# Before/after of the routing benchmark on a shared machine: each instance planned by
# bench_routing.py --only NAME --no-write from two checkouts (each with its own .venv built),
# interleaved, REPS times; one JSON line per run appended to OUT.
#   bash benchmarks/routing/ab_routing.sh BASE_CHECKOUT NEW_CHECKOUT OUT.jsonl NAME...
# REPS="1 2 3" (default "1") numbers the repetitions.
set -euo pipefail
base=$1 new=$2 out=$3
shift 3
for rep in ${REPS:-1}; do
  for inst in "$@"; do
    for side in base tree; do
      if [ "$side" = base ]; then dir=$base; else dir=$new; fi
      line=$(cd "$dir" && nice -n 5 .venv/bin/python benchmarks/routing/bench_routing.py \
        --only "$inst" --no-write 2>/dev/null | head -1)
      echo "{\"side\": \"$side\", \"rep\": $rep, \"row\": $line}" >> "$out"
    done
  done
done
