#!/usr/bin/env bash
# tools/test.sh --sanitize [--quick]: every test in a clang tree built with
# -fsanitize=address,undefined (build-asan/, which also holds the fuzz
# targets of tools/scripts/fuzz.sh), then the tests of the threaded code (the worker
# pool, the generator's reorder buffer, parallel CV and forests) in a
# -fsanitize=thread tree (build-tsan/). Any report fails the run; the
# third-party reports that cannot be fixed here are suppressed, each with its
# reason, in tools/scripts/sanitizers/.
#
# --quick (what .ci/run uses, to stay inside CI's time): in build-asan only
# the parsers' tests, the threaded tests and every fuzz target's replay of its
# seeds and regressions; in build-tsan the worker pool, parallel CV and the
# forests' thread tests (no Bullet, PCL or Mesa code to build). The full run
# takes ~25 min of tests after a ~25 min build on the 2-core machine.
set -euo pipefail
cd "$(dirname "$0")/../.."
quick=false
[ "${1:-}" = "--quick" ] && quick=true
bash tools/install-deps.sh --test
here=$(pwd)
jobs=$(nproc)

source tools/scripts/sanitizers/common.sh
logs=$here/build-asan/sanitizer-reports
sanitizer_env "$here" "$logs"

reports() {  # fails, printing them, when any sanitizer wrote a report
  if compgen -G "$logs/*" >/dev/null; then
    for f in "$logs"/*; do echo "== $f"; head -60 "$f"; done
    return 1
  fi
}

# The parsers of user files, the threaded code and its reorder buffer.
asan_quick=(csv_test numbers_test files_test png_test parallel_test pcd_file_test trajectory_test object_cloud_test
  samples_csv_test poses_csv_test meta_test reader_test samples_writer_test merge_test feature_cache_test
  model_file_test forest_file_test scenario_test)

start=$(date +%s)
configure build-asan address,undefined -DAGPUSH_FUZZ=ON
if $quick; then
  fuzz_targets=$(cd tests/fuzz && ls ./*_fuzz.cc | sed 's|^\./||; s|\.cc$||')
  # shellcheck disable=SC2086
  cmake --build build-asan -j"$jobs" --target "${asan_quick[@]}" $fuzz_targets
  selection=$(printf '%s|' "${asan_quick[@]}" | sed 's/|$//')
  filter=(-L "^($selection)$|^fuzz$")
else
  cmake --build build-asan -j"$jobs"
  filter=()
fi
rm -rf "$logs" && mkdir -p "$logs"
# Left out: the one-node Slurm cluster (a system service, not agpush code) and
# the peak-memory test, whose premise ASan's quarantine and shadow memory break.
(cd build-asan && ctest --output-on-failure -j"$jobs" "${filter[@]}" -E '^slurm\.|PeakMemory' --timeout 1500) ||
  { reports; exit 1; }
reports
echo "sanitize: address,undefined tree passed in $(( $(date +%s) - start )) s"

start=$(date +%s)
if $quick; then
  tsan_tests=(parallel_test cross_validation_test forest_test agpush_forest_test)
  tsan_filter=(--gtest_filter='*Thread*:*Job*:ParallelFor*:ParallelForWorkers*:ResolveJobs*')
else
  tsan_tests=(parallel_test samples_writer_test generator_test cross_validation_test forest_test)
  tsan_filter=()
fi
configure build-tsan thread
cmake --build build-tsan -j"$jobs" --target "${tsan_tests[@]}"
for t in "${tsan_tests[@]}"; do
  exe=$(find build-tsan/tests -type f -name "$t" -perm -u+x | head -1)
  (cd "$(dirname "$exe")" && "./$t" --gtest_brief=1 "${tsan_filter[@]}")
done
echo "sanitize: thread tree passed in $(( $(date +%s) - start )) s"
