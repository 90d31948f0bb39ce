#!/usr/bin/env bash
# CI test on a real Slurm: a one-node cluster (tools/cluster/slurm/local-cluster.sh),
# the generation array of tools/cluster/slurm/generate.sbatch with 4 tasks for
# scenarios/smoke.yaml, the merge job chained with afterok, and the merged
# dataset compared byte for byte with one generated locally with the same
# seed. Skipped (exit 77) only where Slurm cannot be run: not installed, or
# not root.
#
#   slurm_test.sh SOURCE_DIR AGPUSH WORK_DIR
set -euo pipefail
src=$1 agpush=$2 work=$(realpath -m "$3")
rm -rf "$work"
mkdir -p "$work"
cluster="$work/cluster"
trap '"$src/tools/cluster/slurm/local-cluster.sh" stop "$cluster"' EXIT
set +e
env_line=$("$src/tools/cluster/slurm/local-cluster.sh" start "$cluster")
rc=$?
set -e
if [ $rc -eq 77 ]; then echo "SKIPPED: Slurm cannot run here ($env_line)"; exit 77; fi
[ $rc -eq 0 ] || { echo "FAILED: the local Slurm cluster did not start"; exit 1; }
eval "$env_line"

# The tar layout in packs of 2 (five packs of the 9 samples, shards by packs):
# the variables a cluster run passes through; the files layout's shards are
# tested by generate_cli_test.
export AGPUSH="$agpush" SCENARIO="$src/scenarios/smoke.yaml" OUT="$work/run" JOBS=1 LAYOUT=tar PACK_SIZE=2 FEATURES=agsf
mkdir -p "$OUT/logs"
gen=$(sbatch --parsable --array=0-3 --cpus-per-task=1 --export=ALL --output="$OUT/logs/generate-%A_%a.out" \
      "$src/tools/cluster/slurm/generate.sbatch")
merge=$(sbatch --parsable --dependency=afterok:"$gen" --cpus-per-task=1 --export=ALL \
        --output="$OUT/logs/merge-%j.out" --wait "$src/tools/cluster/slurm/merge.sbatch") || {
  echo "FAILED: the merge job did not succeed"; tail -n 20 "$OUT"/logs/*; exit 1; }
echo "generate array $gen, merge $merge done"
grep -h "shard [0-3]/4 (Slurm array task" "$OUT"/logs/generate-*.out | sort
[ "$(ls -d "$OUT"/shard-* | wc -l)" -eq 4 ] || { echo "FAILED: expected 4 shard folders"; exit 1; }

"$agpush" generate "$SCENARIO" --out "$work/local" --jobs 2 --layout tar --pack-size 2 --features agsf 2>/dev/null
if diff -r --exclude=dataset.yaml "$work/local" "$OUT/dataset" >/dev/null; then
  echo "merged Slurm dataset equals the local one ($(ls "$OUT/dataset/packs" | wc -l) packs)"
  echo "1 passed, 0 failed"
else
  diff -rq --exclude=dataset.yaml "$work/local" "$OUT/dataset" | head
  echo "FAILED: the merged dataset differs from the local one"
  exit 1
fi
