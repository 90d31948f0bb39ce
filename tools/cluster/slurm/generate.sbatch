#!/usr/bin/env bash
# One shard of a dataset per array task. The task picks its shard from
# SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN of SLURM_ARRAY_TASK_COUNT (agpush
# generate reads them), and writes a complete dataset folder of its own.
# Safe to resubmit: a shard resumes where a killed or preempted task stopped.
#
#   sbatch --array=0-99 --export=ALL,AGPUSH=/path/agpush,SCENARIO=s.yaml,OUT=/scratch/run \
#          tools/cluster/slurm/generate.sbatch
#
# Optional: SEED (master seed), COUNT (first N samples), JOBS (threads per
# task, default: the CPUs Slurm gave it), NO_DEPTH=1, LAYOUT=tar (packs of
# PACK_SIZE samples, default 1000; shards then hold whole packs p with
# p mod N == I, and the merge links one file per pack), FEATURES=agosf-3,agvfh
# (descriptor matrices stored per pack as the samples are made, so the
# merged dataset is ready to train on).
#SBATCH --job-name=agpush-generate
#SBATCH --cpus-per-task=2
#SBATCH --output=agpush-generate-%A_%a.out
set -euo pipefail
: "${AGPUSH:?set AGPUSH to the agpush executable}"
: "${SCENARIO:?set SCENARIO to the scenario file}"
: "${OUT:?set OUT to the run directory}"
shard=$(( SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN ))
args=(generate "$SCENARIO" --out "$OUT/shard-$(printf %05d "$shard")" --jobs "${JOBS:-${SLURM_CPUS_PER_TASK:-1}}")
[ -n "${SEED:-}" ] && args+=(--seed "$SEED")
[ -n "${COUNT:-}" ] && args+=(--count "$COUNT")
[ -n "${NO_DEPTH:-}" ] && args+=(--no-depth)
[ -n "${LAYOUT:-}" ] && args+=(--layout "$LAYOUT")
[ -n "${PACK_SIZE:-}" ] && args+=(--pack-size "$PACK_SIZE")
[ -n "${FEATURES:-}" ] && args+=(--features "$FEATURES")
# One rasteriser thread per worker renders fastest when tasks share a node.
export LP_NUM_THREADS=0
exec "$AGPUSH" "${args[@]}"
