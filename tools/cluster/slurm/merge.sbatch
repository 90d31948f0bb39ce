#!/usr/bin/env bash
# Merges the shards written by generate.sbatch into OUT/dataset, validates it,
# and (with EVALUATE=1) evaluates the paper's descriptors on it. Chain it after
# the array with --dependency=afterok:<array job id> (submit.sh does).
#SBATCH --job-name=agpush-merge
#SBATCH --cpus-per-task=2
#SBATCH --output=agpush-merge-%j.out
set -euo pipefail
: "${AGPUSH:?set AGPUSH to the agpush executable}"
: "${OUT:?set OUT to the run directory}"
shopt -s nullglob
shards=("$OUT"/shard-*)
[ ${#shards[@]} -gt 0 ] || { echo "merge.sbatch: no shard in $OUT" >&2; exit 1; }
"$AGPUSH" merge "$OUT/dataset" "${shards[@]}"
"$AGPUSH" inspect "$OUT/dataset"
if [ -n "${EVALUATE:-}" ]; then
  "$AGPUSH" evaluate --dataset "$OUT/dataset" --descriptors "${DESCRIPTORS:-paper}" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
    --out "$OUT/results"
fi
