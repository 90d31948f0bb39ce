#!/usr/bin/env bash
# Random-forest training time, side by side on the same matrices in one run:
# agpush (OpenCV RTrees), scikit-learn and ranger, all single-threaded, 500
# trees, mtry = floor(sqrt(584)) = 24, unlimited depth (RTrees: 25, OpenCV's
# cap), 1 sample per leaf. Prints the median of REPEATS fits on 134 x 584 and
# one fit on 10 000 x 584, with ratios to ranger.
#
#   tools/bench/rf_compare.sh [BUILD_DIR] [--small-only]
#
# Needs build/tests/bench/rf_bench (cmake --build build --target rf_bench),
# python3-sklearn and r-cran-ranger (tools/install-deps.sh).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$here/../../build"
small_only=0
for a in "$@"; do
  if [ "$a" = "--small-only" ]; then small_only=1; else build="$a"; fi
done
bench="$build/tests/bench/rf_bench"
[ -x "$bench" ] || { echo "rf_compare: build $bench first (cmake --build build --target rf_bench)" >&2; exit 1; }
trees=500
repeats=5

data="$(mktemp -d)"
trap 'rm -rf "$data"' EXIT
"$bench" write "$data"

rows=()   # "backend|matrix|seconds|baseline-key"
declare -A baseline
run() {   # label matrix key command...
  local label="$1" matrix="$2" key="$3"
  shift 3
  local s
  s="$("$@")"
  rows+=("$label|$matrix|$s|$key")
  echo "  $label on $matrix: ${s} s" >&2
}

echo "rf_compare: timing (this takes a while on 10 000 x 584)..." >&2
small="$data/rf_134x584.csv"
run "agpush (OpenCV RTrees)" "134 x 584" fit "$bench" time "$small" $trees $repeats
run "scikit-learn" "134 x 584" fit /usr/bin/python3 "$here/rf_sklearn.py" "$small" $trees $repeats
run "ranger" "134 x 584" fit Rscript "$here/rf_ranger.R" "$small" $trees $repeats
run "agpush + OOB importance" "134 x 584" imp "$bench" time "$small" $trees 3 importance
run "ranger + permutation importance" "134 x 584" imp Rscript "$here/rf_ranger.R" "$small" $trees 3 permutation
if [ $small_only -eq 0 ]; then
  large="$data/rf_10000x584.csv"
  run "agpush (OpenCV RTrees)" "10000 x 584" fit "$bench" time "$large" $trees 1
  run "scikit-learn" "10000 x 584" fit /usr/bin/python3 "$here/rf_sklearn.py" "$large" $trees 1
  run "ranger" "10000 x 584" fit Rscript "$here/rf_ranger.R" "$large" $trees 1
fi

# The baseline of each (matrix, kind) is ranger's row of that kind.
for r in "${rows[@]}"; do
  IFS='|' read -r label matrix s key <<<"$r"
  case "$label" in ranger*) baseline["$matrix|$key"]="$s" ;; esac
done
echo
echo "RF training, $trees trees, 1 thread, $(nproc) cores on this machine (median of $repeats fits on 134 x 584, 3 with importance, 1 on 10000 x 584)"
printf "%-34s %-12s %10s %16s\n" "backend" "matrix" "seconds" "ratio to ranger"
for r in "${rows[@]}"; do
  IFS='|' read -r label matrix s key <<<"$r"
  ratio="$(awk -v a="$s" -v b="${baseline[$matrix|$key]}" 'BEGIN { printf "%.2f", a / b }')"
  printf "%-34s %-12s %10s %16s\n" "$label" "$matrix" "$s" "$ratio"
done
