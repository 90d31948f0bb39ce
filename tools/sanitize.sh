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

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export LSAN_OPTIONS="suppressions=$here/tools/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$here/tools/sanitizers/ubsan.supp"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$here/tools/sanitizers/tsan.supp"

start=$(date +%s)
configure build-asan address,undefined -DAGPUSH_FUZZ=ON
cmake --build build-asan -j"$jobs"
(cd build-asan && ctest --output-on-failure -j"$jobs" -E '^slurm\.' --timeout 1500)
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
