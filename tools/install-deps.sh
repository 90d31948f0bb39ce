#!/usr/bin/env bash
# Installs the Debian packages agpush needs, in two profiles:
#
#   tools/install-deps.sh          building and running agpush: the CLI and the
#                                  Python module (tools/build.sh), and
#                                  `pip install .` (python3-venv, python3-pip,
#                                  python3-skbuild, python3-setuptools)
#   tools/install-deps.sh --test   that, and what the tests, benchmarks, the
#                                  sanitizer and fuzz trees and the Slurm test
#                                  need (tools/test.sh)
#
# Runtime: Bullet, Eigen, PCL, assimp, OpenCV core, imgproc, ml (the RTrees
# backend) and calib3d (undistorting recorded depth images), OSMesa,
# yaml-cpp, CLI11; libdeflate compresses the depth PNGs and
# libpng reads them (base/png.h); libarchive reads and writes the tar layout's
# packs; liburdfdom reads URDFs for `agpush catalogue import` and
# libmeshoptimizer simplifies the meshes it copies; libnanoflann is the
# descriptors' kd-tree; pybind11-dev, python3-dev and python3-numpy build the
# Python module.
#
# Tests only: GoogleTest and Google Benchmark; OpenCV imgcodecs, zlib,
# libisal, pngcheck and python3-pil check PNGs and are the other encoders
# tests/bench/png_bench.cc compares; clang with its sanitizer runtimes and
# libFuzzer builds the checking trees; python3-pytest runs the Python tests,
# python3-pandas and python3-open3d read datasets without agpush there;
# python3-sklearn and r-cran-ranger are the forest baselines
# (tools/scripts/bench/rf_compare.sh); slurm-wlm and munge run the one-node cluster
# test; universal-ctags measures function lengths (tools/scripts/function_lengths.sh).
# The ROS bag reader of import-real (an optional CMake component: about
# 80 packages, so not in the runtime profile) and the python3 ROS messages
# that write its test bags. chromium opens the 3-D views of `show --out
# X.html` in the browser test (tests/browser), driven by playwright-core from
# npm: --test runs `npm ci` in tests/browser (its package-lock.json pins it)
# with the machine's node, and installs Debian's nodejs and npm only when
# there is no `node` command (another Node, e.g. a newer one, will do).
#
# Idempotent: packages already present are skipped, and `apt-get update` runs
# at most once, only when something is missing.
set -euo pipefail

RUNTIME=(
  build-essential cmake pkg-config git
  libbullet-dev
  libeigen3-dev
  libpcl-dev
  libassimp-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-ml-dev libopencv-calib3d-dev
  libosmesa6-dev
  libdeflate-dev libpng-dev
  libyaml-cpp-dev
  liburdfdom-dev libmeshoptimizer-dev libarchive-dev
  libnanoflann-dev
  libcli11-dev
  pybind11-dev python3-dev python3-numpy
  python3-venv python3-pip python3-setuptools python3-skbuild
)
TEST=(
  libgtest-dev libgmock-dev
  libbenchmark-dev
  libopencv-imgcodecs-dev zlib1g-dev libisal-dev pngcheck python3-pil
  clang libclang-rt-14-dev libfuzzer-14-dev
  python3-pytest python3-pandas python3-open3d
  python3-sklearn
  r-cran-ranger
  slurm-wlm munge
  universal-ctags
  librosbag-dev libsensor-msgs-dev libgeometry-msgs-dev libtf2-dev libtf2-msgs-dev
  python3-rosbag python3-sensor-msgs python3-geometry-msgs python3-tf2-msgs
  chromium
)

BROWSER_TEST_DIR="$(cd "$(dirname "$0")/.." && pwd)/tests/browser"
# The browser test's npm packages, unless the pinned ones are there already.
browser_test_packages() {
  command -v npm >/dev/null || { echo "install-deps: node is installed but npm is not" >&2; exit 1; }
  if npm ls --prefix "$BROWSER_TEST_DIR" --depth=0 >/dev/null 2>&1; then return; fi
  echo "install-deps: npm ci in $BROWSER_TEST_DIR"
  npm ci --prefix "$BROWSER_TEST_DIR" --no-audit --no-fund --loglevel=error
}

WITH_TESTS=false
case "${1:-}" in
  "") PACKAGES=("${RUNTIME[@]}") ;;
  --test)
    PACKAGES=("${RUNTIME[@]}" "${TEST[@]}")
    command -v node >/dev/null || PACKAGES+=(nodejs npm)
    WITH_TESTS=true
    ;;
  --list) printf '%s\n' "${RUNTIME[@]}"; exit 0 ;;
  --list-test) printf '%s\n' "${RUNTIME[@]}" "${TEST[@]}"; exit 0 ;;
  *)
    echo "usage: tools/install-deps.sh [--test | --list | --list-test]" >&2
    exit 2
    ;;
esac

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages already installed"
else
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
if $WITH_TESTS; then browser_test_packages; fi
