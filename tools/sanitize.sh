#!/usr/bin/env bash
# tools/test.sh --sanitize: every test in a clang tree built with
# -fsanitize=address,undefined (build-asan/, which also holds the fuzz
# targets of tools/fuzz.sh), then the tests of the threaded code (the worker
# pool, the generator's reorder buffer, parallel CV and forests) in a
# -fsanitize=thread tree (build-tsan/). Any report fails the run; the
# third-party reports that cannot be fixed here are suppressed, each with its
# reason, in tools/sanitizers/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
here=$(pwd)
jobs=$(nproc)

source tools/sanitizers/common.sh
logs=$here/build-asan/sanitizer-reports
sanitizer_env "$here" "$logs"

reports() {  # fails, printing them, when any sanitizer wrote a report
  if compgen -G "$logs/*" >/dev/null; then
    for f in "$logs"/*; do echo "== $f"; head -60 "$f"; done
    return 1
  fi
}

start=$(date +%s)
configure build-asan address,undefined -DAGPUSH_FUZZ=ON
cmake --build build-asan -j"$jobs"
rm -rf "$logs" && mkdir -p "$logs"
# Left out: the one-node Slurm cluster (a system service, not agpush code) and
# the peak-memory test, whose premise ASan's quarantine and shadow memory break.
(cd build-asan && ctest --output-on-failure -j"$jobs" -E '^slurm\.|PeakMemory' --timeout 1500) || { reports; exit 1; }
reports
echo "sanitize: address,undefined tree passed in $(( $(date +%s) - start )) s"

start=$(date +%s)
tsan_tests=(parallel_test samples_writer_test generator_test cross_validation_test forest_test)
configure build-tsan thread
cmake --build build-tsan -j"$jobs" --target "${tsan_tests[@]}"
for t in "${tsan_tests[@]}"; do
  exe=$(find build-tsan/tests -type f -name "$t" -perm -u+x | head -1)
  (cd "$(dirname "$exe")" && "./$t" --gtest_brief=1)
done
echo "sanitize: thread tree passed in $(( $(date +%s) - start )) s"
