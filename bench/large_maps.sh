#!/usr/bin/env bash
# Decision and episode times where users work. Issue 13: large occluded
# footprints and the laser on rooms 200 x 200, and the ROS building maps at r = 3, one
# `scout run` each (cost-utility 1:15, map seed 1), with the peak memory. Issue 25: a
# published DungeonMap at full resolution (640 x 480, laser range 80, 720 beams) for
# cost-utility, the learned planner and the nearest frontier, and the nearest frontier
# against cost-utility on the ROS maps.
# Usage: bench/large_maps.sh BUILD_DIR [all]   ("all" adds warehouse and Levine,
# which take minutes, and the basement). BUILD_DIR/scout is the binary timed, so a saved binary of
# another commit can be timed in a folder of its own.
set -euo pipefail
build=${1:?usage: bench/large_maps.sh BUILD_DIR [all]}
data=${SCOUT_DATA:-$(dirname "$0")/../../shared/data}
scout="$build/scout"
model=$(dirname "$0")/../models/cost_to_go.json
run() {
  local label=$1 planner=$2
  shift 2
  local out
  out=$( { /usr/bin/time -f "peak %M KB" "$scout" run --planner "$planner" --seed 1 "$@"; } 2>&1)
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
run 'rooms 200 x 200, square r = 3' cost-utility --generator rooms --size 200
run 'rooms 200 x 200, circle r = 10, occlusion' cost-utility --generator rooms --size 200 --sensor circle -r 10 --occlusion
run 'rooms 200 x 200, circle r = 25, occlusion' cost-utility --generator rooms --size 200 --sensor circle -r 25 --occlusion
run 'rooms 200 x 200, laser 360 degrees, range 25' cost-utility --generator rooms --size 200 --sensor laser --range 25 --fov 360 --beams 360
echo
echo '| DungeonMap 103.png, 640 x 480, laser 360 degrees, range 80, 720 beams | decisions | mean decision | episode | peak memory |'
echo '|---|---:|---:|---:|---:|'
dungeon=(--map "$data/dungeon/train/103.png" --sensor laser --range 80 --beams 720 --fov 360)
run 'cost-utility 1:15' cost-utility "${dungeon[@]}"
run 'learned (shipped model)' learned "${dungeon[@]}" --model "$model"
run 'nearest frontier' nearest "${dungeon[@]}"
echo
echo '| ROS map, r = 3 | planner | decisions | mean decision | episode | peak memory |'
echo '|---|---|---:|---:|---:|---:|'
ros=(willow-2010-02-18-0.10.yaml depot.yaml tb3_sandbox.yaml)
if [[ ${2:-} == all ]]; then ros+=(basement_fixed.map.yaml warehouse.yaml levine.yaml); fi
for map in "${ros[@]}"; do
  for planner in nearest cost-utility; do
    run "${map%%.*} | $planner" "$planner" --map "$data/rosmaps/$map"
  done
done
