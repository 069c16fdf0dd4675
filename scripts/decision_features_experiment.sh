#!/usr/bin/env bash
# Issue 9, training and development seeds only: the decision features
# (docs/notebook/learned-planner.md, "Decision features: the shipped recipe"). Reproduces the
# main rows of its "Final features" and families tables:
#
#   data    the round-0 set: cost-utility 1:15 collects on 48 training maps of
#           50 x 50 (base seed 92000001, every 2nd decision, one rollout seed)
#   models  regression, 5 epochs, the last kept, seeds 1 .. 3, on the decision
#           features alone ("d") and with the unknown share ("u", feature 6),
#           each also as the mean of its three seeds ("ens_d", "ens_u": the
#           shipped recipe)
#   play    development maps, one episode per map, S against cost-utility 1:15:
#           rectangles (base seed 62000001) at 50 and 100 (96 maps) and at 75
#           and 150 (48 maps), with N = 15, k = 12 and N = 30, k = 24; rooms
#           (62000002) and mazes (62000003) at 50 and 100 (24 maps)
#
# Every step resumes: the dataset keeps its finished maps, models are trained
# only when missing, the experiments skip finished episodes.
#
# Usage: scripts/decision_features_experiment.sh BUILD_DIR [WORK]
set -euo pipefail
build=$(realpath "${1:?usage: scripts/decision_features_experiment.sh BUILD_DIR [WORK]}")
work=$(realpath -m "${2:-$build/decision-features}")
scout="$build/scout"
python=/usr/bin/python3
cd "$(dirname "$0")/.."  # for scripts/*.py; the paths above are absolute
mkdir -p "$work"
t0=$(date +%s)

"$scout" dataset --label cost-to-go --planner cost-utility --size 50 --maps 48 --every 2 \
  --base-seed 92000001 --out "$work/r0_50" -q
echo "dataset: $(($(date +%s) - t0)) s"

train() {  # name, inputs
  local members=()
  for seed in 1 2 3; do
    local out="$work/$1_s$seed.json"
    [ -f "$out" ] || "$python" scripts/train_cost_to_go.py --data "$work/r0_50" --out "$out" \
      --loss regression --inputs "$2" --epochs 5 --select last --seed "$seed" \
      > /dev/null 2> "$work/train_$1_s$seed.log"
    members+=("$out")
  done
  [ -f "$work/ens_$1.json" ] ||
    "$python" scripts/ensemble_cost_to_go.py --out "$work/ens_$1.json" "${members[@]}" > /dev/null
}
train d decision
train u decision,6

planners() {  # N, k, models...: the learned planner rows of a config
  local n=$1 k=$2
  shift 2
  for m in "$@"; do
    cat <<EOF

[[planners]]
name = "$m-N$n-k$k"
planner = "learned"
model = "$work/$m.json"
N = $n
k = $k
baseline = "cu-1:15"
EOF
  done
}

play() {  # name, map sets (TOML), models...
  local name=$1 sets=$2
  shift 2
  {
    printf 'name = "issue 9: decision features (%s, development maps)"\n' "$name"
    printf 'episodes = 1\nstart = "per-map"\n%s\n' "$sets"
    printf '\n[[planners]]\nname = "cu-1:15"\nplanner = "cost-utility"\n'
    printf '\n[[planners]]\nname = "nearest"\nplanner = "nearest"\nbaseline = "cu-1:15"\n'
    planners 15 12 "$@"
    planners 30 24 "$@"
  } > "$work/$name.toml"
  "$scout" experiment run "$work/$name.toml" --db "$work/$name.sqlite" --progress none > /dev/null
  "$scout" experiment report --db "$work/$name.sqlite" --out "$work/$name" 2> /dev/null |
    grep -E '^\| (dev|rooms|maze) ' | awk -F'|' '$4 !~ /cu-1:15/ {print $2 $3 $4 " S " $16 $17}'
}

rect() {  # sides, maps per side
  printf '\n[[map_sets]]\nname = "dev"\nbase_seed = 62000001\ngenerator = "rectangles"\n'
  printf 'sizes = %s\ncount = %s\n' "$1" "$2"
}
family() {  # name, base seed, generator
  printf '\n[[map_sets]]\nname = "%s"\nbase_seed = %s\ngenerator = "%s"\n' "$1" "$2" "$3"
  printf 'sizes = [50, 100]\ncount = 24\n'
}

play dev96 "$(rect '[50, 100]' 96)" d_s1 u_s3 ens_d ens_u
play dev48 "$(rect '[75, 150]' 48)" d_s1 u_s3 ens_d ens_u
play families "$(family rooms 62000002 rooms)$(family maze 62000003 maze)" ens_u
echo "decision_features_experiment: $(($(date +%s) - t0)) s in all"
