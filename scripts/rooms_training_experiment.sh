#!/usr/bin/env bash
# Issue 9, training and development seeds only: training the learned planner on
# rooms maps too (docs/notebook/learned-planner.md, "Rooms maps in training"). Reproduces the
# rows of its main table:
#
#   data    cost-utility 1:15 collects on training maps, every 2nd decision, one
#           rollout seed: 48 rectangles maps of 50 x 50 (base seed 92000001, the
#           round-0 set) and 48 rooms maps of 50 x 50 (92000101)
#   models  regression on the decision features and the unknown share, the last
#           epoch kept, seeds 1 .. 3 averaged into one network: "rect" (the
#           previously shipped recipe: rectangles only, 5 epochs) and "mix"
#           arms on both sets with pooled or per-dataset label scale
#           (`--scale`) at 5, 3 and 2 epochs
#   play    development maps, one episode per map, N = 30, k = 24, S against
#           cost-utility 1:15: rooms (base seed 62000002) and rectangles
#           (62000001) at 50, 100 and 150, 24 and 32 maps per side
#
# Every step resumes: datasets keep their finished maps, models are trained
# only when missing, the experiment skips finished episodes.
#
# Usage: scripts/rooms_training_experiment.sh BUILD_DIR [WORK]
set -euo pipefail
build=$(realpath "${1:?usage: scripts/rooms_training_experiment.sh BUILD_DIR [WORK]}")
work=$(realpath -m "${2:-$build/rooms-training}")
scout="$build/scout"
python=/usr/bin/python3
cd "$(dirname "$0")/.."  # for scripts/*.py; the paths above are absolute
mkdir -p "$work"
t0=$(date +%s)

"$scout" dataset --label cost-to-go --planner cost-utility --size 50 --maps 48 --every 2 \
  --base-seed 92000001 --out "$work/rect_50" -q
"$scout" dataset --label cost-to-go --planner cost-utility --generator rooms --size 50 \
  --maps 48 --every 2 --base-seed 92000101 --out "$work/rooms_50" -q
echo "datasets: $(($(date +%s) - t0)) s"

train() {  # name, epochs, scale, datasets...
  local name=$1 epochs=$2 scale=$3
  shift 3
  local data=() members=()
  for d in "$@"; do data+=("$work/$d"); done
  for seed in 1 2 3; do
    local out="$work/${name}_s$seed.json"
    [ -f "$out" ] || "$python" scripts/train_cost_to_go.py --data "${data[@]}" --out "$out" \
      --loss regression --inputs decision,6 --epochs "$epochs" --select last \
      --scale "$scale" --seed "$seed" > /dev/null 2> "$work/train_${name}_s$seed.log"
    members+=("$out")
  done
  [ -f "$work/$name.json" ] ||
    "$python" scripts/ensemble_cost_to_go.py --out "$work/$name.json" "${members[@]}" > /dev/null
}
train rect 5 pooled rect_50
for epochs in 5 3 2; do
  train "mix_pooled_e$epochs" "$epochs" pooled rect_50 rooms_50
  train "mix_per_dataset_e$epochs" "$epochs" per-dataset rect_50 rooms_50
done

{
  printf 'name = "issue 9: rooms maps in training (development maps)"\n'
  printf 'episodes = 1\nstart = "per-map"\n'
  printf '\n[[map_sets]]\nname = "rooms"\nbase_seed = 62000002\ngenerator = "rooms"\n'
  printf 'sizes = [50, 100, 150]\ncount = 24\n'
  printf '\n[[map_sets]]\nname = "rect"\nbase_seed = 62000001\ngenerator = "rectangles"\n'
  printf 'sizes = [50, 100, 150]\ncount = 32\n'
  printf '\n[[planners]]\nname = "cu-1:15"\nplanner = "cost-utility"\n'
  printf '\n[[planners]]\nname = "nearest"\nplanner = "nearest"\nbaseline = "cu-1:15"\n'
  for m in rect mix_pooled_e5 mix_pooled_e2 mix_per_dataset_e5 mix_per_dataset_e3 \
    mix_per_dataset_e2; do
    printf '\n[[planners]]\nname = "%s"\nplanner = "learned"\nmodel = "%s"\n' "$m" "$work/$m.json"
    printf 'N = 30\nk = 24\nbaseline = "cu-1:15"\n'
  done
} > "$work/play.toml"
"$scout" experiment run "$work/play.toml" --db "$work/play.sqlite" --progress none > /dev/null
"$scout" experiment report --db "$work/play.sqlite" --out "$work/play" 2> /dev/null |
  grep -E '^\| (rooms|rect) ' | awk -F'|' '$4 !~ /cu-1:15/ {print $2 $3 $4 " S " $16 $17}'
echo "rooms_training_experiment: $(($(date +%s) - t0)) s in all"
