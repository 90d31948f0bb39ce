#!/usr/bin/env bash
# Gathers the cells of a sweep (sweep.sbatch) into OUT/sweep.csv and its plots.
#SBATCH --job-name=agpush-sweep-report
#SBATCH --output=agpush-sweep-report-%j.out
set -euo pipefail
: "${AGPUSH:?set AGPUSH to the agpush executable}"
: "${SWEEP:?set SWEEP to the sweep file}"
: "${OUT:?set OUT to the sweep output directory}"
exec "$AGPUSH" sweep "$SWEEP" --out "$OUT"
