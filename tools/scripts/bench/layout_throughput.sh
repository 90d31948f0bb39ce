#!/usr/bin/env bash
# The storage layouts side by side in one run on this machine: the files
# layout, the tar layout, and the tar layout with descriptors stored as the
# samples are made (generate --features), on scenarios/random.yaml with depth
# images and 2 jobs. For each: samples/s and the ratio to the files layout,
# files on disk, bytes per sample, peak RSS; then the readers on the tar
# dataset: inspect, the C++ reader (evaluate from the stored features and
# from the clouds) and Python's streaming Dataset.
#
#   tools/scripts/bench/layout_throughput.sh [SAMPLES=20000] [FEATURES=agosf-3,agvfh] [KEEP_DIR]
#
# KEEP_DIR keeps the datasets (and reuses a tar+features dataset already
# there, e.g. for the reading rows of a large run).
set -euo pipefail
here=$(cd "$(dirname "$0")/../../.." && pwd)
agpush=${AGPUSH:-$here/build/tools/agpush}
samples=${1:-20000}
features=${2:-agosf-3,agvfh}
work=${3:-$(mktemp -d /tmp/agpush-layout-bench.XXXXXX)}
[ -n "${3:-}" ] || trap 'rm -rf "$work"' EXIT
mkdir -p "$work"
scenario=$here/scenarios/random.yaml

run() {  # name, then generate flags; prints "seconds rss_kb"
  local name=$1; shift
  local out=$work/$name
  if [ -f "$out/dataset.yaml" ] && [ ! -d "$out/.pending" ]; then echo "- -"; return; fi
  /usr/bin/time -f "%e %M" -o "$work/$name.time" \
    "$agpush" generate "$scenario" --out "$out" --count "$samples" --jobs 2 "$@" 2>"$work/$name.log" >/dev/null
  cat "$work/$name.time"
}
files_of() { find "$1" -type f | wc -l; }
bytes_of() { du -sb "$1" | cut -f1; }

declare -A secs rss
for config in files tar tar+features; do
  case $config in
    files) read -r s m < <(run files) ;;
    tar) read -r s m < <(run tar --layout tar) ;;
    tar+features) read -r s m < <(run tar+features --layout tar --features "$features") ;;
  esac
  secs[$config]=$s rss[$config]=$m
done
echo "agpush: $agpush; $samples samples of scenarios/random.yaml with depth, 2 jobs; features: $features"
printf '%-14s %10s %10s %12s %10s %14s %12s\n' layout seconds samples/s "vs files" files "bytes/sample" "peak RSS MB"
for config in files tar tar+features; do
  s=${secs[$config]}
  rate=$(awk -v n="$samples" -v s="$s" 'BEGIN { if (s == "-") print "-"; else printf "%.1f", n / s }')
  ratio=$(awk -v a="${secs[files]}" -v b="$s" 'BEGIN { if (a == "-" || b == "-") print "-"; else printf "%.3f", a / b }')
  printf '%-14s %10s %10s %12s %10d %14d %12s\n' "$config" "$s" "$rate" "$ratio" "$(files_of "$work/$config")" \
    "$(( $(bytes_of "$work/$config") / samples ))" "$(awk -v k="${rss[$config]}" 'BEGIN { if (k == "-") print "-"; else printf "%.0f", k / 1024 }')"
done

echo
echo "reading the tar+features dataset ($samples samples):"
timed() {  # label, command...: prints the label, seconds, samples/s and peak RSS
  local label=$1; shift
  /usr/bin/time -f "%e %M" -o "$work/read.time" "$@" >/dev/null 2>"$work/read.log" || { cat "$work/read.log"; exit 1; }
  read -r s m <"$work/read.time"
  printf '  %-58s %8.1f s %10.0f samples/s %8.0f MB\n' "$label" "$s" "$(awk -v n="$samples" -v s="$s" 'BEGIN { print n / s }')" \
    "$(awk -v k="$m" 'BEGIN { print k / 1024 }')"
}
tf=$work/tar+features
timed "inspect (every member decoded and checked)" "$agpush" inspect "$tf"
first=${features%%,*}
timed "evaluate $first --trials 1 --folds 5 (stored features)" \
  "$agpush" evaluate --dataset "$tf" --descriptors "$first" --trials 1 --folds 5 --jobs 2 --importance none --no-cache \
  --out "$work/eval-stored"
cut -d, -f1-5 "$work/eval-stored/results.csv" | sed 's/^/    /'
timed "train --descriptor $first (stored features)" \
  "$agpush" train --dataset "$tf" --descriptor "$first" --jobs 2 --no-cache --out "$work/model.agmodel"
PYTHONPATH=$here/build/python /usr/bin/python3 - "$tf" "$first" <<'EOF'
import sys, time
import agpush
d = agpush.Dataset(sys.argv[1])
start = time.perf_counter()
n = 0
for sample in d.iter_samples(valid_only=False, depth=True):
    n += 1
seconds = time.perf_counter() - start
label = "Python Dataset.iter_samples(depth=True): cloud, depth, CSVs"
print(f"  {label:58s} {seconds:8.1f} s {n / seconds:10.0f} samples/s")
start = time.perf_counter()
X, y, ids = d.features(sys.argv[2])
label = f"Python Dataset.features({sys.argv[2]!r})"
print(f"  {label:58s} {time.perf_counter() - start:8.2f} s   X {X.shape}")
EOF
