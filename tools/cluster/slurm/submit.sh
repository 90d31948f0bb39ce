#!/usr/bin/env bash
# Submits a sharded generation and its merge, chained with afterok:
#
#   tools/cluster/slurm/submit.sh generate SCENARIO OUT SHARDS [sbatch options...]
#   tools/cluster/slurm/submit.sh sweep SWEEP OUT [sbatch options...]
#
# AGPUSH (default: build/tools/agpush beside this script) and the optional
# variables of generate.sbatch pass through the environment. Prints the job
# ids. Resubmitting the same command resumes: complete shards and cells are
# kept, interrupted ones continue.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
export AGPUSH=${AGPUSH:-$here/../../../build/tools/agpush}
what=${1:?usage: submit.sh generate|sweep ...}
shift
case "$what" in
  generate)
    export SCENARIO=$(realpath "${1:?SCENARIO}") OUT=$(realpath -m "${2:?OUT}"); shards=${3:?SHARDS}; shift 3
    mkdir -p "$OUT/logs"
    gen=$(sbatch --parsable --array=0-$((shards - 1)) --export=ALL --output="$OUT/logs/generate-%A_%a.out" "$@" \
          "$here/generate.sbatch")
    merge=$(sbatch --parsable --dependency=afterok:"$gen" --export=ALL --output="$OUT/logs/merge-%j.out" "$@" \
            "$here/merge.sbatch")
    echo "generate array $gen, merge $merge" ;;
  sweep)
    export SWEEP=$(realpath "${1:?SWEEP}") OUT=$(realpath -m "${2:?OUT}"); shift 2
    mkdir -p "$OUT/logs"
    cells=$("$AGPUSH" sweep "$SWEEP" --cells)
    arr=$(sbatch --parsable --array=0-$((cells - 1)) --export=ALL --output="$OUT/logs/cell-%A_%a.out" "$@" \
          "$here/sweep.sbatch")
    rep=$(sbatch --parsable --dependency=afterok:"$arr" --export=ALL --output="$OUT/logs/report-%j.out" "$@" \
          "$here/report.sbatch")
    echo "sweep array $arr ($cells cells), report $rep" ;;
  *) echo "submit.sh: unknown '$what' (generate or sweep)" >&2; exit 1 ;;
esac
