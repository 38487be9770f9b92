#!/usr/bin/env bash
# The suite's flakiness check: `make test` ROUNDS times in a row while BURNERS CPU-bound processes
# run beside it (a shared machine's load), stopping at the first red round.
#   tools/test_under_load.sh [ROUNDS=3] [BURNERS=2]
# Prints each round's wall time and result; exits with the first failing round's status.
set -uo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-3}
burners=${2:-2}
pids=()
stop_burners() { for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done; }
trap stop_burners EXIT INT TERM
for _ in $(seq "$burners"); do
    python3 -c 'while True: pass' &
    pids+=($!)
done
mkdir -p build
for round in $(seq "$rounds"); do
    start=$(date +%s)
    make test > "build/test-under-load-$round.log" 2>&1
    status=$?
    echo "round $round/$rounds: exit $status in $(( $(date +%s) - start )) s beside $burners burners" \
         "(load $(cut -d' ' -f1-3 /proc/loadavg)); log build/test-under-load-$round.log"
    [ "$status" -eq 0 ] || exit "$status"
done
