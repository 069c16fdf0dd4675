#!/usr/bin/env bash
# Issue 9, development maps only: does the learned planner lose less at
# L = 100 when it is also trained on maps of the size it plays?
#
#   data:  cost-utility 1:15 collects states on training maps (base seed
#          92000001, every 2nd decision, one rollout seed): the round-0 set of
#          48 maps of 50 x 50 (the shipped model's data), and 24 maps of
#          100 x 100 (the map-seed rule salts the seed with the size, so these
#          are maps of their own, still in the training range).
#   train: the shipped recipe (scripts/make_learned_model.sh: regression on
#          the scalars, 64-32, 25 epochs at most, seed 1) on each of
#            A  the 50 x 50 set alone (the shipped model's data again),
#            B  both sets,
#            C  the 100 x 100 set alone.
#   play:  configs/beyond_dev_learned.toml's development maps (base seed
#          62000001, rectangles, 1 episode), "dev24" (24 maps of 50 x 50 and
#          24 of 100 x 100) and "dev96" (96 of each; its first 24 are dev24's),
#          with cost-utility 1:15, the nearest frontier and the three models;
#          S against cost-utility 1:15, paired over maps.
# Every step resumes: datasets keep their finished maps, models are trained
# only when missing, the experiment skips finished episodes.
#
# Usage: scripts/played_sizes_experiment.sh BUILD_DIR [WORK]
set -euo pipefail
build=$(realpath "${1:?usage: scripts/played_sizes_experiment.sh BUILD_DIR [WORK]}")
work=$(realpath -m "${2:-$build/played-sizes}")
scout="$build/scout"
python=/usr/bin/python3
cd "$(dirname "$0")/.."  # for scripts/train_cost_to_go.py; the paths above are absolute
mkdir -p "$work"
t0=$(date +%s)

"$scout" dataset --label cost-to-go --planner cost-utility --size 50 --maps 48 --every 2 \
  --base-seed 92000001 --out "$work/r0_50" -q
"$scout" dataset --label cost-to-go --planner cost-utility --size 100 --maps 24 --every 2 \
  --base-seed 92000001 --out "$work/r0_100" -q
echo "datasets: $(($(date +%s) - t0)) s"

train() {  # arm, data folders...
  local arm=$1
  shift
  [ -f "$work/model_$arm.json" ] ||
    "$python" scripts/train_cost_to_go.py --data "$@" --out "$work/model_$arm.json" \
      --loss regression --inputs scalars --epochs 25 --seed 1 \
      > "$work/train_$arm.json" 2> "$work/train_$arm.log"
  echo "model $arm: $(cat "$work/train_$arm.json")"
}
train A "$work/r0_50"
train B "$work/r0_50" "$work/r0_100"
train C "$work/r0_100"

play() {  # label, maps per size
  local config="$work/$1.toml"
  # configs/beyond_dev_learned.toml's map set and planners, with the three models.
  cat > "$config" <<EOF
name = "issue 9: training maps at the played sizes ($1, development maps)"
episodes = 1
start = "per-map"

[[map_sets]]
name = "dev"
base_seed = 62000001
generator = "rectangles"
sizes = [50, 100]
count = $2

[[planners]]
name = "cu-1:15"
planner = "cost-utility"

[[planners]]
name = "nearest"
planner = "nearest"
baseline = "cu-1:15"
EOF
  for arm in A B C; do
    cat >> "$config" <<EOF

[[planners]]
name = "learned-$arm"
planner = "learned"
model = "$(realpath "$work/model_$arm.json")"
baseline = "cu-1:15"
EOF
  done
  "$scout" experiment run "$config" --db "$work/$1.sqlite" --progress none > /dev/null
  "$scout" experiment report --db "$work/$1.sqlite" --out "$work/$1" | grep -E '^\| dev'
}
play dev24 24
play dev96 96
echo "played_sizes_experiment: $(($(date +%s) - t0)) s in all"
