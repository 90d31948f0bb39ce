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

configure() {  # build dir, sanitizers, extra flags...
  local dir=$1 sanitize=$2
  shift 2
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" \
    -DAGPUSH_SANITIZE="$sanitize" -DAGPUSH_BUILD_BENCHMARKS=OFF "$@" >/dev/null
}

# Reports go to files: the test main captures each test's stderr, and a
# sanitizer that halts the process would take its report with it.
# alloc_dealloc_mismatch=0: PCL's classes allocate with Eigen's aligned
# operator new inside the uninstrumented library (malloc, for ASan) and are
# deleted by agpush's instrumented code (operator delete); every such pair is
# reported, and none is a bug.
logs=$here/build-asan/sanitizer-reports
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1:alloc_dealloc_mismatch=0:log_path=$logs/asan"
export LSAN_OPTIONS="suppressions=$here/tools/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$here/tools/sanitizers/ubsan.supp:log_path=$logs/ubsan"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$here/tools/sanitizers/tsan.supp"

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
