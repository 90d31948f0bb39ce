#!/usr/bin/env bash
# Random-forest training time, side by side on the same matrices in one run:
# agpush's own forest, OpenCV RTrees, scikit-learn and ranger, all
# single-threaded unless the row says otherwise, 500 trees,
# mtry = floor(sqrt(584)) = 24, unlimited depth (RTrees: 25, OpenCV's cap),
# 1 sample per leaf. Prints the median of 5 fits on 134 x 584 and one fit on
# 10 000 x 584 (agpush: median of 3), with ratios to ranger, then the goals
# of the agpush forest as ratios measured in this run. With --large, also one agpush fit on
# a 100 000 x 584 matrix on 2 threads (and one with noise labels, the worst
# case), with their wall time and peak RSS.
#
#   tools/scripts/bench/rf_compare.sh [BUILD_DIR] [--small-only] [--large]
#
# Needs build/tests/bench/rf_bench (cmake --build build --target rf_bench),
# python3-sklearn and r-cran-ranger (tools/install-deps.sh), and /usr/bin/time
# for --large. The machine should be quiet (see `uptime`): the ratios are
# only as good as the slowest competitor's luck.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$here/../../../build"
small_only=0
large=0
for a in "$@"; do
  case "$a" in
    --small-only) small_only=1 ;;
    --large) large=1 ;;
    *) build="$a" ;;
  esac
done
bench="$build/tests/bench/rf_bench"
[ -x "$bench" ] || { echo "rf_compare: build $bench first (cmake --build build --target rf_bench)" >&2; exit 1; }
trees=500
repeats=5

data="$(mktemp -d)"
trap 'rm -rf "$data"' EXIT
"$bench" write "$data"

rows=()   # "label|matrix|seconds|key"
declare -A seconds_of
declare -A cores_of   # rf_bench's "the fits used X cores; other processes Y cores"
run() {   # label matrix key command...
  local label="$1" matrix="$2" key="$3"
  shift 3
  local s
  if ! s="$("$@" 2>"$data/stderr")"; then
    cat "$data/stderr" >&2
    echo "rf_compare: $label on $matrix failed" >&2
    exit 1
  fi
  rows+=("$label|$matrix|$s|$key")
  seconds_of["$label|$matrix"]="$s"
  cores_of["$label|$matrix"]="$(sed -n 's/^rf_bench: the fits used \(.*\)$/\1/p' "$data/stderr")"
  echo "  $label on $matrix: ${s} s ${cores_of[$label|$matrix]}" >&2
}

echo "rf_compare: timing on $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg) (this takes a while on 10 000 x 584)..." >&2
small="$data/rf_134x584.csv"
run "agpush" "134 x 584" fit "$bench" time "$small" $trees $repeats
run "agpush + permutation importance" "134 x 584" imp "$bench" time "$small" $trees $repeats --importance
run "opencv-rtrees" "134 x 584" fit "$bench" time "$small" $trees $repeats --backend opencv-rtrees
run "opencv-rtrees + OOB importance" "134 x 584" imp "$bench" time "$small" $trees 3 --backend opencv-rtrees --importance
run "scikit-learn" "134 x 584" fit /usr/bin/python3 "$here/rf_sklearn.py" "$small" $trees $repeats
run "ranger" "134 x 584" fit Rscript "$here/rf_ranger.R" "$small" $trees $repeats
run "ranger + permutation importance" "134 x 584" imp Rscript "$here/rf_ranger.R" "$small" $trees 3 permutation
if [ $small_only -eq 0 ]; then
  big="$data/rf_10000x584.csv"
  # agpush's fits are short: the median of 3, so that a burst of load on the
  # shared machine does not decide the thread-scaling ratio.
  run "agpush" "10000 x 584" fit "$bench" time "$big" $trees 3
  run "agpush, 2 threads" "10000 x 584" fit2 "$bench" time "$big" $trees 3 --threads 2
  run "agpush + permutation importance" "10000 x 584" imp "$bench" time "$big" $trees 3 --importance
  run "opencv-rtrees" "10000 x 584" fit "$bench" time "$big" $trees 1 --backend opencv-rtrees
  run "scikit-learn" "10000 x 584" fit /usr/bin/python3 "$here/rf_sklearn.py" "$big" $trees 1
  run "ranger" "10000 x 584" fit Rscript "$here/rf_ranger.R" "$big" $trees 1
fi
echo "rf_compare: done, load average $(cut -d' ' -f1-3 /proc/loadavg)" >&2

ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }

echo
echo "RF training, $trees trees, 1 thread unless stated, $(nproc) cores on this machine (median of $repeats fits on 134 x 584, 3 for RTrees with importance; on 10000 x 584 median of 3 for agpush, 1 fit otherwise)"
printf "%-34s %-12s %10s %16s\n" "backend" "matrix" "seconds" "ratio to ranger"
for r in "${rows[@]}"; do
  IFS='|' read -r label matrix s key <<<"$r"
  base="${seconds_of[ranger|$matrix]}"
  [ "$key" = imp ] && base="${seconds_of[ranger + permutation importance|$matrix]:-}"
  if [ -n "$base" ]; then printf "%-34s %-12s %10s %16s\n" "$label" "$matrix" "$s" "$(ratio "$s" "$base")"
  else printf "%-34s %-12s %10s %16s\n" "$label" "$matrix" "$s" "-"; fi
done

echo
echo "agpush goals (ratios of this run)"
printf "%-58s %8s %8s\n" "ratio" "value" "goal"
goal() { printf "%-58s %8s %8s\n" "$1" "$2" "$3"; }
goal "agpush / ranger, 134 x 584" "$(ratio "${seconds_of[agpush|134 x 584]}" "${seconds_of[ranger|134 x 584]}")" "<= 0.6"
goal "agpush with importance / agpush, 134 x 584" \
  "$(ratio "${seconds_of[agpush + permutation importance|134 x 584]}" "${seconds_of[agpush|134 x 584]}")" "<= 3"
if [ $small_only -eq 0 ]; then
  goal "agpush / ranger, 10000 x 584" "$(ratio "${seconds_of[agpush|10000 x 584]}" "${seconds_of[ranger|10000 x 584]}")" "<= 0.5"
  goal "agpush 1 thread / 2 threads, 10000 x 584" \
    "$(ratio "${seconds_of[agpush|10000 x 584]}" "${seconds_of[agpush, 2 threads|10000 x 584]}")" ">= 1.8"
  echo "  (the 2-thread fits used ${cores_of[agpush, 2 threads|10000 x 584]:-?}: the ratio needs both cores free)"
  goal "agpush with importance / agpush, 10000 x 584" \
    "$(ratio "${seconds_of[agpush + permutation importance|10000 x 584]}" "${seconds_of[agpush|10000 x 584]}")" "<= 5"
fi

if [ $large -eq 1 ]; then
  echo
  echo "agpush, 100000 x 584 generated in memory, 500 trees, 2 threads (noise: labels carry no signal, trees grow to single rows)"
  printf "%-10s %12s %14s %12s %12s %14s\n" "labels" "fit seconds" "process wall" "nodes/tree" "peak RSS MiB" "goal"
  for variant in signal noise; do
    echo "rf_compare: one agpush fit on 100 000 x 584 ($variant), 2 threads..." >&2
    flag=""
    [ "$variant" = noise ] && flag="--noise"
    /usr/bin/time -v "$bench" synthetic 100000 $trees --threads 2 $flag >"$data/large.out" 2>"$data/large.time"
    rss_kb="$(awk -F': ' '/Maximum resident set size/ {print $2}' "$data/large.time")"
    wall="$(awk -F': ' '/Elapsed \(wall clock\)/ {print $2}' "$data/large.time")"
    per_tree="$(sed -n 's/^rf_bench: [0-9]* nodes (\([0-9]*\) per tree.*/\1/p' "$data/large.time")"
    printf "%-10s %12s %14s %12s %12s %14s\n" "$variant" "$(cat "$data/large.out")" "$wall" "$per_tree" \
      "$(awk -v k="$rss_kb" 'BEGIN { printf "%.0f", k / 1024 }')" "<= 300 s, 2 GiB"
  done
fi
