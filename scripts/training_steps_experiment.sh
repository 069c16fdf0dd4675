#!/usr/bin/env bash
# Issue 9, training and development seeds only: the five-fold data of
# scripts/more_data_experiment.sh at other numbers of gradient steps, and the
# shipped rectangles data with five times the rooms data (docs/notebook/learned-planner.md,
# "Gradient steps and data mixes"). Reproduces the rows of its table:
#
#   data    the datasets of more_data_experiment.sh (240 rectangles maps of
#           50 x 50, base seed 92000001, and 240 rooms maps, 92000101; made
#           here when WORK lacks them) and the shipped model's 48 rectangles
#           maps (the first 48 of the 240)
#   models  regression on the shipped inputs (decision features and the
#           unknown share), per-dataset scale, 2 epochs, the last epoch kept,
#           seeds 1 .. 3 averaged: all 480 maps in batches of 2560 and of 640
#           decisions (half and twice the shipped model's gradient steps; 1280
#           is more_data_experiment.sh's arm at the same steps); 48 rectangles
#           + 240 rooms maps in batches of 256 (the shipped batch) and of 768
#           (the shipped steps)
#   play    96 development maps per side, one episode per map, N = 30, k =
#           24: rooms at 150 (base seed 62000002) and rectangles at 50, 100
#           and 150 (62000001); S against cost-utility 1:15, against the
#           nearest frontier on rooms, and paired against the shipped model
#
# Every step resumes: datasets keep their finished maps, models are trained
# only when missing, the experiment skips finished episodes. WORK defaults to
# more_data_experiment.sh's, to share its datasets.
#
# Usage: scripts/training_steps_experiment.sh BUILD_DIR [WORK]
set -euo pipefail
build=$(realpath "${1:?usage: scripts/training_steps_experiment.sh BUILD_DIR [WORK]}")
work=$(realpath -m "${2:-$build/more-data}")
scout="$build/scout"
python=/usr/bin/python3
cd "$(dirname "$0")/.."  # for scripts/*.py; the paths above are absolute
source scripts/dev_play.sh
mkdir -p "$work"
t0=$(date +%s)

collect() {  # generator, maps, base seed, folder
  "$scout" dataset --label cost-to-go --planner cost-utility --generator "$1" --size 50 \
    --maps "$2" --every 2 --base-seed "$3" --out "$work/$4" -q
}
collect rectangles 240 92000001 rect_240
collect rooms 240 92000101 rooms_240
collect rectangles 48 92000001 rect_48
echo "datasets: $(($(date +%s) - t0)) s"

t1=$(date +%s)
train_ensemble all_b2560 decision,6 2 2560 rect_240 rooms_240
train_ensemble all_b640 decision,6 2 640 rect_240 rooms_240
train_ensemble rect48_rooms240_b256 decision,6 2 256 rect_48 rooms_240
train_ensemble rect48_rooms240_b768 decision,6 2 768 rect_48 rooms_240
echo "training: $(($(date +%s) - t1)) s"

{
  play_header "issue 9: gradient steps and data mixes, 96 development maps per side"
  play_map_set rooms 62000002 rooms "150" 96
  play_map_set rect 62000001 rectangles "50, 100, 150" 96
  play_classic_planners
  play_learned shipped "$(realpath models/cost_to_go.json)"
  for m in all_b2560 all_b640 rect48_rooms240_b256 rect48_rooms240_b768; do
    play_learned "$m" "$work/$m.json"
  done
} > "$work/steps96.toml"
play_rows "$work/steps96.toml" "$work/steps96.sqlite" "$work/steps96" "" "rooms|rect" \
  '^ (nearest|shipped|all|rect48)' S
play_rows "$work/steps96.toml" "$work/steps96.sqlite" "$work/steps96-vs-nearest" nearest rooms \
  '^ (shipped|all|rect48)' "vs nearest"
play_rows "$work/steps96.toml" "$work/steps96.sqlite" "$work/steps96-vs-shipped" shipped \
  "rooms|rect" '^ (all|rect48)' "vs shipped"
echo "training_steps_experiment: $(($(date +%s) - t0)) s in all"
