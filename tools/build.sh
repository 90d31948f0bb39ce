#!/usr/bin/env bash
# Installs missing dependencies, configures and builds agpush into build/.
# Usage: tools/build.sh            (Release, all targets)
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
