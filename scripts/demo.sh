#!/usr/bin/env bash
# `make demo`: one episode of the paper's planner on a random 50 x 50 map, with
# pictures. The planner "paper" loads the shipped H3 model
# (models/h3_d40_T1.pt, gamma = 1: 1:12:1:20). Usage: scripts/demo.sh BUILD_DIR OUT_DIR
set -euo pipefail
build=${1:-build}
out=${2:-demo}
"$build/scout" run --size 50 --seed 1 --planner paper --out "$out"
"$build/scout" run --size 50 --seed 1 --compare paper cost-utility --out "$out/compare" --quiet
echo
echo "demo: pictures in $out/ (snapshot_*.png, episode.gif) and $out/compare/compare.png;"
echo "      open $out/replay.html (or $out/compare/replay.html) in a browser to replay every decision"
