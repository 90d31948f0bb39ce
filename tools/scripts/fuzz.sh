#!/usr/bin/env bash
# tools/test.sh --fuzz: runs every libFuzzer target of tests/fuzz for a
# bounded time (AGPUSH_FUZZ_SECONDS, default 45), two at a time, starting
# from its seeds (files of this repository) and regressions. A crash, a hang
# (-timeout), running out of memory (-rss_limit_mb) or a sanitizer report
# fails the run and leaves the input in build-asan/fuzz/<target>/: copy it to
# tests/fuzz/regressions/<target>/ once fixed. Prints executions per target.
set -euo pipefail
cd "$(dirname "$0")/../.."
here=$(pwd)
seconds=${AGPUSH_FUZZ_SECONDS:-45}
source tools/scripts/sanitizers/common.sh
if [ ! -x build-asan/tests/fuzz/pcd_fuzz ]; then
  bash tools/install-deps.sh --test
  configure build-asan address,undefined -DAGPUSH_FUZZ=ON
fi
# Only the targets: the tests of the tree are tools/scripts/sanitize.sh's.
# shellcheck disable=SC2046
cmake --build build-asan -j"$(nproc)" --target $(cd tests/fuzz && ls ./*_fuzz.cc | sed 's|^\./||; s|\.cc$||')
sanitizer_env "$here"  # reports stay in each target's libFuzzer log

run() {  # target name: fuzzes it, prints "name executions exec/s"
  local name=$1 work=build-asan/fuzz/$1
  rm -rf "$work/corpus" && mkdir -p "$work/corpus"
  while read -r seed; do [ -n "$seed" ] && cp "$seed" "$work/corpus/"; done <"build-asan/tests/fuzz/$name.seeds"
  [ -d "tests/fuzz/regressions/$name" ] && cp "tests/fuzz/regressions/$name"/* "$work/corpus/" 2>/dev/null || true
  if ! (cd "$work" && TMPDIR=$PWD "$here/build-asan/tests/fuzz/${name}_fuzz" corpus -max_total_time="$seconds" \
        -timeout=20 -rss_limit_mb=4096 -max_len=65536 -print_final_stats=1 -artifact_prefix="$PWD/" >log 2>&1); then
    echo "FAIL $name: see $work/log"
    tail -40 "$work/log"
    return 1
  fi
  awk -v n="$name" '/stat::number_of_executed_units/ {e=$2} /stat::average_exec_per_sec/ {r=$2}
       END {printf "%-16s %10d %8d\n", n, e, r}' "$work/log"
}
export -f run
export seconds here
printf '%-16s %10s %8s\n' target executions exec/s
ls build-asan/tests/fuzz/*.seeds | xargs -n1 basename | sed 's/\.seeds$//' |
  xargs -P 2 -I{} bash -c 'run {}'
