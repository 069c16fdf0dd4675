#!/usr/bin/env bash
# The learned planner's shipped model (models/cost_to_go.json): cost-to-go
# datasets on training maps, DAgger rounds, training. `make model-learned`.
#
#   round 0: cost-utility 1:15 collects states on training maps of random
#            rectangles (base seed 92000001) and of rooms (92000101), every
#            candidate labelled by the clairvoyant rollout; a model is trained
#            on them.
#   round r: the learned planner with the previous model collects states on
#            fresh training maps of both families (base seeds 92000001 + r and
#            92000101 + r), labelled the same way; aggregated with every
#            earlier round; retrained.
# Each round's model is evaluated on development maps (base seeds 62000001
# rectangles and 62000002 rooms, configs/beyond_dev_learned.toml), and S
# against cost-utility is printed; the round with the best worst row ships.
# Every step resumes: datasets keep their finished maps, and a model is
# retrained only when missing. WORK (default build/learned-model) holds it all.
#
# Usage: scripts/make_learned_model.sh BUILD_DIR [WORK]
set -euo pipefail
build=${1:-build}
work=${2:-$build/learned-model}
scout="$build/scout"
python=/usr/bin/python3
rounds=${SCOUT_DAGGER_ROUNDS:-2}
maps0=${SCOUT_MAPS_ROUND0:-48}
maps=${SCOUT_MAPS_PER_ROUND:-24}
# The recipe chosen on development maps (docs/notebook/learned-planner.md, "Decision
# features: the shipped recipe"): regression on the decision features and the
# unknown share, each dataset's labels in units of its own spread, 2 epochs,
# the last epoch kept; three training seeds averaged.
train_args=(--loss regression --inputs decision,6 --epochs 2 --select last --scale per-dataset)
seeds=(1 2 3)
mkdir -p "$work"
t0=$(date +%s)

dataset() {  # round, planner, model (or ""): the round's rectangles and rooms sets
  local round=$1 planner=$2 model=$3
  local extra=()
  # The learned planner collects as configs/beyond.toml plays it (N = 30, k = 24).
  [ -n "$model" ] && extra=(--planner-model "$model" --planner-N 30 --planner-k 24)
  local count=$maps
  [ "$round" = 0 ] && count=$maps0
  "$scout" dataset --label cost-to-go --planner "$planner" "${extra[@]}" --size 50 \
    --maps "$count" --every 2 --base-seed $((92000001 + round)) --out "$work/round$round" -q
  "$scout" dataset --label cost-to-go --planner "$planner" "${extra[@]}" --generator rooms \
    --size 50 --maps "$count" --every 2 --base-seed $((92000101 + round)) \
    --out "$work/round${round}_rooms" -q
}

evaluate() {  # model, label: prints the table, records the mean and worst S of "learned"
  sed "s|@MODEL@|$1|" configs/beyond_dev_learned.toml > "$work/dev_$2.toml"
  rm -rf "$work/dev_$2.sqlite" "$work/dev_$2"
  "$scout" experiment run "$work/dev_$2.toml" --db "$work/dev_$2.sqlite" --progress none > /dev/null
  "$scout" experiment report --db "$work/dev_$2.sqlite" --out "$work/dev_$2" | grep -E '^\| dev' || true
  "$python" -c 'import json, sys
rows = json.load(open(sys.argv[1]))["rows"]
s = [r["comparison"]["s"] for r in rows if r["planner"] == "learned"]
open(sys.argv[2], "w").write(f"{sum(s) / len(s)}\n")
open(sys.argv[3], "w").write(f"{min(s)}\n")' "$work/dev_$2/summary.json" "$work/dev_$2.mean_s" \
    "$work/dev_$2.min_s"
}

data=()
model=""
for round in $(seq 0 "$rounds"); do
  if [ "$round" = 0 ]; then
    dataset 0 cost-utility ""
  else
    dataset "$round" learned "$model"
  fi
  data+=("$work/round$round" "$work/round${round}_rooms")
  model="$work/model_round$round.json"
  if [ ! -f "$model" ]; then
    members=()
    for seed in "${seeds[@]}"; do
      member="$work/model_round${round}_seed$seed.json"
      [ -f "$member" ] || "$python" scripts/train_cost_to_go.py --data "${data[@]}" \
        --out "$member" "${train_args[@]}" --seed "$seed" \
        > "$work/train_round${round}_seed$seed.json" 2> "$work/train_round${round}_seed$seed.log"
      echo "round $round, seed $seed: $(cat "$work/train_round${round}_seed$seed.json")"
      members+=("$member")
    done
    "$python" scripts/ensemble_cost_to_go.py --out "$model" "${members[@]}" > /dev/null
  fi
  echo "round $round, development maps (S against cost-utility 1:15):"
  evaluate "$(realpath "$model")" "round$round"
done
# Ship the round whose worst development row (family and side) is best: the
# targets hold at every side, so a round is as good as its weakest size.
best=$(for round in $(seq 0 "$rounds"); do echo "$(cat "$work/dev_round$round.min_s") $round"; done |
  sort -g -r | head -n 1)
echo "development S per round, mean and worst row: $(for r in $(seq 0 "$rounds"); do
  printf '%s: %.2f / %.2f %%  ' "$r" "$(cat "$work/dev_round$r.mean_s")" "$(cat "$work/dev_round$r.min_s")"; done)"
cp "$work/model_round${best#* }.json" models/cost_to_go.json
echo "models/cost_to_go.json <- round ${best#* } ($(( $(date +%s) - t0 )) s in all)"
