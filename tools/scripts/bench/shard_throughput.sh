#!/usr/bin/env bash
# Shard throughput on one node: a real one-node Slurm cluster
# (tools/cluster/slurm/local-cluster.sh) runs the generation of N samples of
# scenarios/random.yaml as 1, 2 and 4 array tasks (each task 1 worker
# thread), and the table gives samples/s against the single task.
#
#   tools/scripts/bench/shard_throughput.sh [SAMPLES=1000]
set -euo pipefail
here=$(cd "$(dirname "$0")/../../.." && pwd)
agpush=$here/build/tools/agpush
samples=${1:-1000}
work=$(mktemp -d /tmp/agpush-shard-bench.XXXXXX)
trap '"$here/tools/cluster/slurm/local-cluster.sh" stop "$work/cluster"; rm -rf "$work"' EXIT
eval "$("$here/tools/cluster/slurm/local-cluster.sh" start "$work/cluster")"
printf '%-12s %10s %12s %14s %10s\n' "array tasks" "samples" "wall [s]" "samples/s" "vs 1 task"
base=""
for tasks in 1 2 4; do
  out=$work/run$tasks
  mkdir -p "$out/logs"
  start=$(date +%s.%N)
  AGPUSH=$agpush SCENARIO=$here/scenarios/random.yaml OUT=$out COUNT=$samples JOBS=1 NO_DEPTH=1 \
    sbatch --parsable --wait --array=0-$((tasks - 1)) --cpus-per-task=1 --export=ALL \
    --output="$out/logs/%A_%a.out" "$here/tools/cluster/slurm/generate.sbatch" >/dev/null
  # sbatch --wait polls the controller every few seconds: take the end from
  # the shards' last written samples.csv instead.
  end=$(stat -c %.Y "$out"/shard-*/samples.csv | sort -n | tail -1)
  wall=$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')
  rate=$(awk -v n="$samples" -v w="$wall" 'BEGIN { print n / w }')
  [ -z "$base" ] && base=$rate
  printf '%-12s %10d %12.2f %14.1f %9.2fx\n' "$tasks" "$samples" "$wall" "$rate" "$(awk -v r="$rate" -v b="$base" 'BEGIN { print r / b }')"
done
