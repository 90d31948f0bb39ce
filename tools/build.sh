#!/usr/bin/env bash
# Installs missing runtime dependencies (tools/install-deps.sh), configures
# build/ (Release) and builds what running agpush needs: the CLI
# (build/tools/agpush) and the Python module (build/python). A fresh build/
# is configured without the tests and benchmarks; tools/test.sh turns them on.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
options=(-DCMAKE_BUILD_TYPE=Release)
if [ ! -f build/CMakeCache.txt ]; then
  options+=(-DAGPUSH_BUILD_TESTS=OFF -DAGPUSH_BUILD_BENCHMARKS=OFF)
fi
cmake -S . -B build "${options[@]}" >/dev/null
cmake --build build -j"$(nproc)" --target agpush agpush_python
