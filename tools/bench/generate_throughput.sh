#!/usr/bin/env bash
# End-to-end generation throughput (simulate + render + segment + write) for
# scenarios/random.yaml, with 1 and 2 jobs, with and without depth images,
# measured in one run on this machine, and the profile of where the time
# goes (agpush generate --profile).
#
#   tools/bench/generate_throughput.sh [SAMPLES=600]
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
agpush=$here/build/tools/agpush
samples=${1:-600}
work=$(mktemp -d /tmp/agpush-generate-bench.XXXXXX)
trap 'rm -rf "$work"' EXIT
rate() {  # jobs, extra flags; prints samples/s
  local out=$work/run-$1-${2:-depth}
  local start end
  start=$(date +%s.%N)
  "$agpush" generate "$here/scenarios/random.yaml" --out "$out" --count "$samples" --jobs "$1" ${2:-} --profile \
    2>"$out.log" >/dev/null
  end=$(date +%s.%N)
  awk -v n="$samples" -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", n / (b - a) }'
}
printf '%-10s %6s %12s %16s %12s\n' "depth" "jobs" "samples/s" "samples/s/core" "2 jobs / 1"
for flags in "" "--no-depth"; do
  one=$(rate 1 "$flags")
  two=$(rate 2 "$flags")
  label=$([ -z "$flags" ] && echo "with" || echo "without")
  printf '%-10s %6d %12s %16s %12s\n' "$label" 1 "$one" "$one" "-"
  printf '%-10s %6d %12s %16s %12s\n' "$label" 2 "$two" "$(awk -v r="$two" 'BEGIN { printf "%.1f", r / 2 }')" \
    "$(awk -v a="$two" -v b="$one" 'BEGIN { printf "%.2fx", a / b }')"
done
echo
echo "profile, 1 job with depth ($samples samples):"
sed -n '/^profile/,$p' "$work/run-1-depth.log" | tail -n +2
