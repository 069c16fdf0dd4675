#!/usr/bin/env bash
# `make model`: the shipped H3 model models/h3_d40_T1.pt (and its card), in the
# paper's setting d = 40, T = 1: the default training dataset (240 training
# maps of 50 x 50, base seed 91000001, no evaluation seed), then training with a
# fixed seed on one libtorch thread, so the result is the same on every run.
# Usage: scripts/make_model.sh BUILD_DIR [OUT_MODEL]
set -euo pipefail
build=${1:-build}
out=${2:-models/h3_d40_T1.pt}
data="$build/h3-data-d40-T1"
"$build/scout" dataset --d 40 --T 1 --maps 240 --every 2 --out "$data"
"$build/scout" train --data "$data" --out "$out" --epochs 12 --patience 3 \
  --max-samples 150000 --seed 1 --threads 1
