#!/usr/bin/env bash
# One grid cell of a sweep per array task (cell = SLURM_ARRAY_TASK_ID -
# SLURM_ARRAY_TASK_MIN); every task writes OUT/cells/<cell>.csv. Cells that
# share a dataset generate it once: the first task holds its lock while the
# others wait. Afterwards `agpush sweep SWEEP --out OUT` (report.sbatch)
# gathers the cells into OUT/sweep.csv and draws the plots.
#
#   n=$("$AGPUSH" sweep "$SWEEP" --cells)       # how many cells
#   sbatch --array=0-$((n-1)) --export=ALL,AGPUSH=...,SWEEP=...,OUT=... tools/cluster/slurm/sweep.sbatch
#SBATCH --job-name=agpush-sweep
#SBATCH --cpus-per-task=2
#SBATCH --output=agpush-sweep-%A_%a.out
set -euo pipefail
: "${AGPUSH:?set AGPUSH to the agpush executable}"
: "${SWEEP:?set SWEEP to the sweep file}"
: "${OUT:?set OUT to the sweep output directory}"
export LP_NUM_THREADS=0
exec "$AGPUSH" sweep "$SWEEP" --out "$OUT" --cell $(( SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN )) \
  --jobs "${SLURM_CPUS_PER_TASK:-1}"
