#!/usr/bin/env bash
# End-to-end generation throughput (simulate + render + segment + write) for
# scenarios/random.yaml, with 1 and 2 jobs, with and without depth images,
# measured in one run on this machine, and the profile of where the time
# goes (agpush generate --profile).
#
#   tools/scripts/bench/generate_throughput.sh [SAMPLES=600] [REPEATS=3]
#
# Each configuration runs REPEATS times, round-robin (so that a slow spell of
# a shared machine falls on all four alike), and the table gives the median
# rate. AGPUSH=/path/to/agpush measures another build (e.g. an older commit's)
# with this same script.
set -euo pipefail
here=$(cd "$(dirname "$0")/../../.." && pwd)
agpush=${AGPUSH:-$here/build/tools/agpush}
samples=${1:-600}
repeats=${2:-3}
work=$(mktemp -d /tmp/agpush-generate-bench.XXXXXX)
trap 'rm -rf "$work"' EXIT
rate() {  # jobs, repeat, extra flags; prints samples/s
  local out=$work/run-$1-${3:-depth}-$2
  local start end
  start=$(date +%s.%N)
  "$agpush" generate "$here/scenarios/random.yaml" --out "$out" --count "$samples" --jobs "$1" ${3:-} --profile \
    2>"$out.log" >/dev/null
  end=$(date +%s.%N)
  [ "$2" = 1 ] && [ "$1" = 1 ] && [ -z "${3:-}" ] && cp "$out.log" "$work/profile.log"
  rm -rf "$out"
  awk -v n="$samples" -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", n / (b - a) }'
}
reference() {  # the machine's own 2-vs-1 ratio: a CPU-bound loop, once serially twice, then as 2 processes
  local loop='awk "BEGIN { for (i = 0; i < 2e7; i++) s += i % 7; print s }" >/dev/null'
  local a b c
  a=$(date +%s.%N); eval "$loop"; eval "$loop"; b=$(date +%s.%N)
  eval "$loop" & eval "$loop" & wait
  c=$(date +%s.%N)
  awk -v a="$a" -v b="$b" -v c="$c" 'BEGIN { printf "%.2f", (b - a) / (c - b) }'
}
median() { tr ' ' '\n' | grep . | sort -g | awk '{ v[NR] = $1 } END { printf "%.1f", NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
declare -A runs
for r in $(seq 1 "$repeats"); do
  for flags in "" "--no-depth"; do
    for jobs in 1 2; do runs["$jobs$flags"]+="$(rate "$jobs" "$r" "$flags") "; done
  done
  runs[reference]+="$(reference) "
done
echo "agpush: $agpush ($samples samples, median of $repeats runs)"
printf '%-10s %6s %12s %16s %12s   %s\n' "depth" "jobs" "samples/s" "samples/s/core" "2 jobs / 1" "runs"
for flags in "" "--no-depth"; do
  one=$(echo "${runs[1$flags]}" | median)
  two=$(echo "${runs[2$flags]}" | median)
  label=$([ -z "$flags" ] && echo "with" || echo "without")
  printf '%-10s %6d %12s %16s %12s   %s\n' "$label" 1 "$one" "$one" "-" "${runs[1$flags]}"
  printf '%-10s %6d %12s %16s %12s   %s\n' "$label" 2 "$two" "$(awk -v r="$two" 'BEGIN { printf "%.1f", r / 2 }')" \
    "$(awk -v a="$two" -v b="$one" 'BEGIN { printf "%.2fx", a / b }')" "${runs[2$flags]}"
done
echo "machine: 2 copies of a CPU-bound loop at once run $(echo "${runs[reference]}" | median)x as fast as one after" \
  "the other (runs: ${runs[reference]}): the ceiling for a CPU-bound program on this machine"
echo
echo "profile, 1 job with depth ($samples samples, first run):"
sed -n '/^profile/,$p' "$work/profile.log" | tail -n +2
