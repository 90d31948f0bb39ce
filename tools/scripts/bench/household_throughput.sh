#!/usr/bin/env bash
# Generation of scenarios/household.yaml (73 scanned objects) against
# scenarios/random.yaml (the 12-object catalogue) in one run on this
# machine: samples/s with and without depth images on JOBS jobs, then the
# household dataset's object x label matrix and invalid reasons (inspect).
#
#   tools/scripts/bench/household_throughput.sh [SAMPLES=2000] [JOBS=2] [KEEP_DIR]
#
# KEEP_DIR, when given, keeps the household dataset with depth there (for
# `agpush show --sheet`).
set -euo pipefail
here=$(cd "$(dirname "$0")/../../.." && pwd)
agpush=${AGPUSH:-$here/build/tools/agpush}
samples=${1:-2000}
jobs=${2:-2}
work=$(mktemp -d /tmp/agpush-household-bench.XXXXXX)
trap 'rm -rf "$work"' EXIT
rate() {  # scenario, out, extra flags; prints samples/s
  local start end
  start=$(date +%s.%N)
  "$agpush" generate "$here/scenarios/$1.yaml" --out "$2" --count "$samples" --jobs "$jobs" ${3:-} 2>"$2.log" >/dev/null
  end=$(date +%s.%N)
  awk -v n="$samples" -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", n / (b - a) }'
}
echo "| scenario | depth | samples/s ($jobs jobs) |"
echo "|---|---|---|"
for scenario in random household; do
  for depth in with without; do
    flags=""; [ "$depth" = without ] && flags="--no-depth"
    r=$(rate "$scenario" "$work/$scenario-$depth" "$flags")
    echo "| $scenario | $depth | $r |"
  done
done
echo
"$agpush" inspect "$work/household-with" || true
if [ -n "${3:-}" ]; then rm -rf "$3"; mv "$work/household-with" "$3"; fi
