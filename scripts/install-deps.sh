#!/usr/bin/env bash
# The one list of Debian packages scout needs. Installs only what is missing, so a
# machine that already has everything pays nothing (no apt-get update).
set -euo pipefail

packages=(
  build-essential cmake ccache pkg-config
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libtomlplusplus-dev libyaml-cpp-dev
  libpng-dev libgif-dev libsqlite3-dev
  # zlib: large replay.html files store their data deflated (viewer/replay_document.hpp).
  zlib1g-dev
  # The LP of the optimum's lower bound (include/scout/optimum/lp_bound.hpp).
  libglpk-dev
  libtorch-dev
  # The Python package: pybind11 against Debian's /usr/bin/python3, its tests, and
  # PyTorch for H3 models written in Python.
  pybind11-dev python3-dev python3-numpy python3-pytest python3-torch
  # Debian's libtorch calls BLAS through the libblas.so.3 alternative; without
  # OpenBLAS that is the reference BLAS, and H3's linear layers run 12x slower.
  libopenblas0-openmp
  python3-matplotlib
  # Experiments and label generation on a Dask cluster (python/scout/distributed.py).
  python3-distributed
  # A one-node Slurm for the job-array test (scripts/slurm_one_node.sh).
  slurm-wlm
  # The replay viewer's browser tests (web/test/browser_test.mjs): headless Chromium.
  chromium
)
# The replay viewer (web/) is built with node and npm. A machine that already
# has an npm command (nodesource's nodejs, say) keeps it: Debian's npm package
# would conflict with another node, so it is installed only when npm is missing.
if ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
