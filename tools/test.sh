#!/usr/bin/env bash
# The test command: installs missing dependencies, builds, and runs every test.
#
#   tools/test.sh              the test profile of install-deps.sh, the normal Release
#                              build (build/) with tests and benchmarks, and all its tests
#   tools/test.sh --sanitize   every test under ASan+UBSan (build-asan/, clang), and
#                              the threaded tests under TSan (build-tsan/);
#                              --sanitize --quick: the parsers', threads' and
#                              fuzz replays' tests only (tools/scripts/sanitize.sh)
#   tools/test.sh --fuzz       each libFuzzer target of tests/fuzz for
#                              AGPUSH_FUZZ_SECONDS (default 45) in build-asan/
#
# .ci/run runs all three, in this order (--sanitize --quick, and fuzzing for
# 20 s per target, to stay inside CI's time).
set -euo pipefail
cd "$(dirname "$0")/.."
case "${1:-}" in
  "")
    bash tools/install-deps.sh --test
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DAGPUSH_BUILD_TESTS=ON -DAGPUSH_BUILD_BENCHMARKS=ON >/dev/null
    cmake --build build -j"$(nproc)"
    cd build
    ctest --output-on-failure -j"$(nproc)"
    ;;
  --sanitize) bash tools/scripts/sanitize.sh "${2:-}" ;;
  --fuzz) bash tools/scripts/fuzz.sh ;;
  *)
    echo "usage: tools/test.sh [--sanitize | --fuzz]" >&2
    exit 2
    ;;
esac
