#!/usr/bin/env bash
# Installs every Debian package agpush needs to build, test and benchmark:
# python3-pandas and python3-open3d read datasets without agpush in the tests,
# python3-sklearn and r-cran-ranger are the baselines of
# tools/bench/rf_compare.sh, slurm-wlm and munge run the one-node cluster test.
# libdeflate-dev compresses agpush's depth PNGs; libpng-dev, pngcheck and
# python3-pil check them in the tests; zlib1g-dev and libisal-dev are the
# other deflate libraries tests/bench/png_bench.cc compares. clang with its
# sanitizer runtimes and libFuzzer builds the checking trees of
# `tools/test.sh --sanitize` and `--fuzz`. pybind11-dev, python3-dev and
# python3-numpy build the Python module (tools/python), python3-pytest tests it.
# libarchive-dev writes and reads the tar layout's packs. liburdfdom-dev reads
# URDFs for `agpush catalogue import`, libmeshoptimizer-dev
# simplifies the visual meshes it copies. libnanoflann-dev is the kd-tree of
# the descriptors' neighbour search.
# Idempotent: packages already present are skipped, and `apt-get update` runs
# at most once, only when something is missing.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config git
  libbullet-dev libbullet-extras-dev
  libeigen3-dev
  libpcl-dev
  libassimp-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-ml-dev
  libosmesa6-dev
  libdeflate-dev libpng-dev zlib1g-dev libisal-dev pngcheck python3-pil
  libyaml-cpp-dev
  liburdfdom-dev libmeshoptimizer-dev libarchive-dev
  libnanoflann-dev
  libcli11-dev
  libgtest-dev libgmock-dev
  libbenchmark-dev
  clang libclang-rt-14-dev libfuzzer-14-dev
  pybind11-dev python3-dev python3-numpy python3-pytest
  python3-pandas python3-open3d
  python3-sklearn
  r-cran-ranger
  slurm-wlm munge
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
