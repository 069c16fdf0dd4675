#!/usr/bin/env bash
# Decision and episode times where users work (issue 13): large occluded
# footprints and the laser on rooms 200 x 200, and the ROS building maps at r = 3. One
# `scout run` each (cost-utility 1:15, map seed 1), with the peak memory.
# Usage: bench/large_maps.sh BUILD_DIR [all]   ("all" adds warehouse and Levine,
# which take minutes).
set -euo pipefail
build=${1:?usage: bench/large_maps.sh BUILD_DIR [all]}
data=${SCOUT_DATA:-$(dirname "$0")/../../shared/data}
scout="$build/scout"
run() {
  local label=$1
  shift
  local out
  out=$( { /usr/bin/time -f "peak %M KB" "$scout" run --planner cost-utility --seed 1 "$@"; } 2>&1)
  local decisions per_decision wall peak
  decisions=$(sed -n 's/.*decisions \([0-9]*\),.*/\1/p' <<<"$out")
  per_decision=$(sed -n 's/.*, \([0-9.e+]*\) us per decision.*/\1/p' <<<"$out")
  wall=$(sed -n 's/.*wall time \([0-9.e+]*\) ms.*/\1/p' <<<"$out")
  peak=$(sed -n 's/^peak \([0-9]*\) KB/\1/p' <<<"$out")
  awk -v l="$label" -v n="$decisions" -v d="$per_decision" -v w="$wall" -v p="$peak" \
    'BEGIN { printf "| %s | %s | %.3f ms | %.2f s | %d MB |\n", l, n, d / 1000, w / 1000, p / 1024 }'
}
echo '| setting | decisions | mean decision | episode | peak memory |'
echo '|---|---:|---:|---:|---:|'
run 'rooms 200 x 200, square r = 3' --generator rooms --size 200
run 'rooms 200 x 200, circle r = 10, occlusion' --generator rooms --size 200 --sensor circle -r 10 --occlusion
run 'rooms 200 x 200, circle r = 25, occlusion' --generator rooms --size 200 --sensor circle -r 25 --occlusion
run 'rooms 200 x 200, laser 360 degrees, range 25' --generator rooms --size 200 --sensor laser --range 25 --fov 360 --beams 360
run 'MIT basement (1300 x 1300), r = 3' --map "$data/rosmaps/basement_fixed.map.yaml"
run 'willow (566 x 608), r = 3' --map "$data/rosmaps/willow-2010-02-18-0.10.yaml"
if [[ ${2:-} == all ]]; then
  run 'warehouse (1006 x 1674), r = 3' --map "$data/rosmaps/warehouse.yaml"
  run 'Levine (2048 x 2048), r = 3' --map "$data/rosmaps/levine.yaml"
fi
