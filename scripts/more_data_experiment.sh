#!/usr/bin/env bash
# Issue 9, training and development seeds only: does the learned planner gain
# from five times the training data, with the shipped inputs or with the map
# views that overfit on 48 maps per family? (docs/notebook/learned-planner.md, "Five times
# the training data"). Reproduces the rows of its table:
#
#   data    cost-utility 1:15 collects on training maps, every 2nd decision,
#           one rollout seed: 240 rectangles maps of 50 x 50 (base seed
#           92000001) and 240 rooms maps of 50 x 50 (92000101); the first 48 of
#           each are the shipped model's maps
#   models  regression, per-dataset scale, 2 epochs, the last epoch kept,
#           seeds 1 .. 3 averaged: the shipped inputs (decision features and
#           the unknown share) in batches of 1280 decisions (as many gradient
#           steps as the shipped model's) and of 256 (five times as many); and
#           the shipped inputs plus the three map views (local, middle,
#           global: 384 more inputs), batches of 256
#   play    development maps, one episode per map, N = 30, k = 24, S against
#           cost-utility 1:15: rooms (base seed 62000002) and rectangles
#           (62000001) at 50, 100 and 150, 24 and 32 maps per side; and every
#           model against the nearest frontier on rooms; then 96 maps per side
#           (rooms at 150, rectangles at 50, 100 and 150) for the shipped model
#           and the five-fold data at its number of steps, paired with each other
#
# Every step resumes: datasets keep their finished maps, models are trained
# only when missing, the experiment skips finished episodes.
#
# Usage: scripts/more_data_experiment.sh BUILD_DIR [WORK]
set -euo pipefail
build=$(realpath "${1:?usage: scripts/more_data_experiment.sh BUILD_DIR [WORK]}")
work=$(realpath -m "${2:-$build/more-data}")
scout="$build/scout"
python=/usr/bin/python3
cd "$(dirname "$0")/.."  # for scripts/*.py; the paths above are absolute
source scripts/dev_play.sh
mkdir -p "$work"
t0=$(date +%s)

"$scout" dataset --label cost-to-go --planner cost-utility --size 50 --maps 240 --every 2 \
  --base-seed 92000001 --out "$work/rect_240" -q
echo "rectangles: $(($(date +%s) - t0)) s"
"$scout" dataset --label cost-to-go --planner cost-utility --generator rooms --size 50 \
  --maps 240 --every 2 --base-seed 92000101 --out "$work/rooms_240" -q
echo "datasets: $(($(date +%s) - t0)) s"

t1=$(date +%s)
train_ensemble shipped_inputs_b1280 decision,6 2 1280 rect_240 rooms_240
train_ensemble shipped_inputs_b256 decision,6 2 256 rect_240 rooms_240
train_ensemble views_b256 decision,6,local,middle,global 2 256 rect_240 rooms_240
echo "training: $(($(date +%s) - t1)) s"

{
  play_header "issue 9: five times the training data (development maps)"
  play_map_set rooms 62000002 rooms "50, 100, 150" 24
  play_map_set rect 62000001 rectangles "50, 100, 150" 32
  play_classic_planners
  play_learned shipped "$(realpath models/cost_to_go.json)"
  for m in shipped_inputs_b1280 shipped_inputs_b256 views_b256; do
    play_learned "$m" "$work/$m.json"
  done
} > "$work/play.toml"
play_rows "$work/play.toml" "$work/play.sqlite" "$work/play" "" "rooms|rect" '^ (nearest|shipped|views)' S
play_rows "$work/play.toml" "$work/play.sqlite" "$work/play-vs-nearest" nearest rooms \
  '^ (shipped|views)' "vs nearest"

# The larger development set: 96 maps per side (the first 24 / 32 are the
# maps above), the shipped model against the five-fold data at its steps.
{
  play_header "issue 9: five times the training data, 96 development maps per side"
  play_map_set rooms 62000002 rooms "150" 96
  play_map_set rect 62000001 rectangles "50, 100, 150" 96
  play_classic_planners
  play_learned shipped "$(realpath models/cost_to_go.json)"
  play_learned shipped_inputs_b1280 "$work/shipped_inputs_b1280.json"
} > "$work/play96.toml"
play_rows "$work/play96.toml" "$work/play96.sqlite" "$work/play96" "" "rooms|rect" \
  '^ (nearest|shipped)' S
play_rows "$work/play96.toml" "$work/play96.sqlite" "$work/play96-vs-nearest" nearest rooms \
  '^ shipped' "vs nearest"
play_rows "$work/play96.toml" "$work/play96.sqlite" "$work/play96-vs-shipped" shipped "rooms|rect" \
  b1280 "vs shipped"
echo "more_data_experiment: $(($(date +%s) - t0)) s in all"
