# Sourced by tools/scripts/sanitize.sh and tools/scripts/fuzz.sh: the checking trees'
# configuration and the sanitizers' run-time options, in one place.

# configure BUILD_DIR SANITIZERS [cmake flags...]: a clang tree at -O1 with
# line tables, agpush's own code instrumented.
configure() {
  local dir=$1 sanitize=$2
  shift 2
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" \
    -DAGPUSH_SANITIZE="$sanitize" -DAGPUSH_BUILD_BENCHMARKS=OFF -DAGPUSH_BUILD_PYTHON=OFF "$@" >/dev/null
}

# sanitizer_env ROOT [REPORT_DIR]: exports the options. With REPORT_DIR the
# reports go to files there: the test main captures each test's stderr, and
# a sanitizer that halts the process would take its report with it.
# alloc_dealloc_mismatch=0: PCL's classes allocate with Eigen's aligned
# operator new inside the uninstrumented library (malloc, for ASan) and are
# deleted by agpush's instrumented code (operator delete); every such pair is
# reported, and none is a bug.
sanitizer_env() {
  local root=$1 asan_log="" ubsan_log=""
  if [ -n "${2:-}" ]; then
    asan_log=":log_path=$2/asan"
    ubsan_log=":log_path=$2/ubsan"
  fi
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1:alloc_dealloc_mismatch=0$asan_log"
  export LSAN_OPTIONS="suppressions=$root/tools/scripts/sanitizers/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$root/tools/scripts/sanitizers/ubsan.supp$ubsan_log"
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$root/tools/scripts/sanitizers/tsan.supp"
}
