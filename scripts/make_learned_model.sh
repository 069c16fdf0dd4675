#!/usr/bin/env bash
# The learned planner's shipped model (models/cost_to_go.json): cost-to-go
# datasets on training maps, DAgger rounds, training. `make model-learned`.
#
#   round 0: cost-utility 1:15 collects states on training maps (base seed
#            92000001), every candidate labelled by the clairvoyant rollout;
#            a model is trained on them.
#   round r: the learned planner with the previous model collects states on
#            fresh training maps (base seed 92000001 + r), labelled the same
#            way; aggregated with every earlier round; retrained.
# Each round's model is evaluated on development maps (base seed 62000001,
# configs/beyond_dev_learned.toml), and S against cost-utility is printed.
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
# The recipe chosen on development maps (configs/README.md, "How the learned
# planner was chosen"): regression on the decision features and the unknown
# share, 5 epochs, the last epoch kept; three training seeds averaged.
train_args=(--loss regression --inputs decision,6 --epochs 5 --select last)
seeds=(1 2 3)
mkdir -p "$work"
t0=$(date +%s)

dataset() {  # round, planner, model (or "")
  local round=$1 planner=$2 model=$3
  local extra=()
  # The learned planner collects as configs/beyond.toml plays it (N = 30, k = 24).
  [ -n "$model" ] && extra=(--planner-model "$model" --planner-N 30 --planner-k 24)
  local count=$maps
  [ "$round" = 0 ] && count=$maps0
  "$scout" dataset --label cost-to-go --planner "$planner" "${extra[@]}" --size 50 \
    --maps "$count" --every 2 --base-seed $((92000001 + round)) --out "$work/round$round" -q
}

evaluate() {  # model, label: prints the table, records the mean S of "learned"
  sed "s|@MODEL@|$1|" configs/beyond_dev_learned.toml > "$work/dev_$2.toml"
  rm -rf "$work/dev_$2.sqlite" "$work/dev_$2"
  "$scout" experiment run "$work/dev_$2.toml" --db "$work/dev_$2.sqlite" --progress none > /dev/null
  "$scout" experiment report --db "$work/dev_$2.sqlite" --out "$work/dev_$2" | grep -E '^\| dev' || true
  "$python" -c 'import json, sys
rows = json.load(open(sys.argv[1]))["rows"]
s = [r["comparison"]["s"] for r in rows if r["planner"] == "learned"]
print(sum(s) / len(s))' "$work/dev_$2/summary.json" > "$work/dev_$2.mean_s"
}

data=()
model=""
for round in $(seq 0 "$rounds"); do
  if [ "$round" = 0 ]; then
    dataset 0 cost-utility ""
  else
    dataset "$round" learned "$model"
  fi
  data+=("$work/round$round")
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
# Ship the round with the best mean S on the development maps.
best=$(for round in $(seq 0 "$rounds"); do echo "$(cat "$work/dev_round$round.mean_s") $round"; done |
  sort -g -r | head -n 1)
echo "development mean S per round: $(for r in $(seq 0 "$rounds"); do printf '%s: %.2f %%  ' "$r" "$(cat "$work/dev_round$r.mean_s")"; done)"
cp "$work/model_round${best#* }.json" models/cost_to_go.json
echo "models/cost_to_go.json <- round ${best#* } ($(( $(date +%s) - t0 )) s in all)"
