#!/usr/bin/env bash
# Issue 9, development maps only: does a less noisy cost-to-go label (the mean
# of K rollout seeds, common random numbers) make a better learned planner?
#
#   data:  cost-utility 1:15 collects states on the round-0 training maps
#          (base seed 92000001, 50 x 50, every 2nd decision); the same
#          decisions are labelled twice, with 1 and with K rollout seeds
#          (rollout seed m is the same for every K, so the K = 1 label is the
#          first of the K). A second arm labels more maps with one seed
#          (SCOUT_MORE_MAPS training maps of the same base seed, the first 48
#          the same): more decisions instead of less noise, at about the
#          same labelling cost as K = 4 on 48 maps.
#   train: scripts/train_cost_to_go.py, 64-32 hidden, 25 epochs at most,
#          seed 1: regression on the scalars (the shipped recipe), on scalars +
#          global view and on all 392 inputs; listwise and pairwise on the
#          scalars; each once on each dataset; and the shipped recipe with
#          training seeds SCOUT_SPREAD_SEEDS (default "2 3") on each dataset;
#          on the more-decisions arm also with batches larger by its factor
#          of maps (the same number of gradient steps), seeds 1 2 3.
#   score: validation regret (every 5th map) on the trainer's own labels and,
#          for every model and the shipped models/cost_to_go.json, on the
#          K-seed labels (scripts/ctg_regret.py).
#   play:  development maps only (configs/beyond_dev_learned.toml: base seed
#          62000001, rectangles, 1 episode): "dev24", its 24 maps of 50 x 50
#          and 24 of 100 x 100, and "dev96", the same set with 96 maps per
#          size (its first 24 are dev24's), each with cost-utility 1:15, the
#          nearest frontier, the shipped model and every trained model; S
#          against cost-utility 1:15 and against the shipped model (paired
#          over maps).
# Every step resumes: datasets keep their finished maps, models are trained
# only when missing, the experiment skips finished episodes.
#
# Usage: scripts/label_noise_experiment.sh BUILD_DIR [WORK]
#   SCOUT_ROLLOUT_SEEDS (default 4), SCOUT_NOISE_MAPS (default 48),
#   SCOUT_MORE_MAPS (default 240; 0: no more-decisions arm),
#   SCOUT_DEV_MAPS (default 96), SCOUT_JOBS (2),
#   SCOUT_NOISE_VARIANTS (INPUTS:LOSS words; default "scalars:regression
#   scalars,global:regression scalars,local,middle,global:regression
#   scalars:listwise scalars:pairwise").
set -euo pipefail
build=${1:-build}
work=${2:-$build/label-noise}
scout="$build/scout"
python=/usr/bin/python3
seeds=${SCOUT_ROLLOUT_SEEDS:-4}
maps=${SCOUT_NOISE_MAPS:-48}
more=${SCOUT_MORE_MAPS:-240}
variants=${SCOUT_NOISE_VARIANTS:-scalars:regression scalars,global:regression scalars,local,middle,global:regression scalars:listwise scalars:pairwise}
spread=${SCOUT_SPREAD_SEEDS:-2 3}
jobs=${SCOUT_JOBS:-2}
mkdir -p "$work"
t0=$(date +%s)
stamp() { echo "[$(( $(date +%s) - t0 )) s] $*"; }

# Datasets as FOLDER:K:MAPS (the same base seed, so the first maps are shared).
datasets=("k1:1:$maps" "k$seeds:$seeds:$maps")
[ "$more" -gt 0 ] && datasets+=("k1x$more:1:$more")
for d in "${datasets[@]}"; do
  IFS=: read -r folder k count <<< "$d"
  s=$(date +%s)
  "$scout" dataset --label cost-to-go --planner cost-utility --size 50 --maps "$count" --every 2 \
    --base-seed 92000001 --rollout-seeds "$k" -j "$jobs" --out "$work/$folder" -q
  stamp "dataset $folder: $("$python" -c 'import json, sys
c = json.load(open(sys.argv[1]))
print(c["counts"]["samples"], "samples,", c["counts"]["recorded_decisions"], "decisions,",
      round(c["generation_seconds"]), "s of map time")' "$work/$folder/card.json") ($(( $(date +%s) - s )) s wall here)"
done
# The two labellings must hold the same decisions (only the labels differ).
"$python" -c 'import numpy as np, sys
a, b = sys.argv[1], sys.argv[2]
for f in ("features", "decision_ids", "map_ids"):
    if not np.array_equal(np.load(f"{a}/{f}.npy"), np.load(f"{b}/{f}.npy")):
        sys.exit(f"{f}.npy differs between {a} and {b}")' "$work/k1" "$work/k$seeds"
# How noisy a label is: the K = 1 label is the first of the K seeds, so
# var(c1 - cK) = (1 - 1/K) s2, with s2 the variance of one seed's centred label
# about its candidate's expectation; the noise share of a labelling is its noise
# variance (s2 / K) over its centred variance.
"$python" - "$work/k1" "$work/k$seeds" "$seeds" > "$work/noise.json" <<'EOF'
import json, sys
import numpy as np
c1 = np.load(f"{sys.argv[1]}/centred.npy").astype(np.float64)
ck = np.load(f"{sys.argv[2]}/centred.npy").astype(np.float64)
k = int(sys.argv[3])
s2 = np.var(c1 - ck) / (1 - 1 / k) if k > 1 else float("nan")
print(json.dumps({"K": k, "centred_std_k1": float(c1.std()), "centred_std_kK": float(ck.std()),
                  "one_seed_noise_std": float(np.sqrt(s2)),
                  "noise_share_k1": float(s2 / c1.var()),
                  "noise_share_kK": float(s2 / k / ck.var()),
                  "corr_c1_cK": float(np.corrcoef(c1, ck)[0, 1])}))
EOF
stamp "label noise: $(cat "$work/noise.json")"

models=()
for d in "${datasets[@]}"; do
  folder=${d%%:*}
  for variant in $variants; do
    in=${variant%:*}
    loss=${variant#*:}
    name="$folder-${in//,/+}-$loss"
    name=${name/scalars+local+middle+global/all}
    model="$work/model_$name.json"
    [ -f "$model" ] || "$python" scripts/train_cost_to_go.py --data "$work/$folder" --out "$model" \
      --loss "$loss" --inputs "$in" --epochs 25 --seed 1 \
      > "$work/train_$name.json" 2> "$work/train_$name.log"
    stamp "trained $name: $(cat "$work/train_$name.json")"
    models+=("$name")
  done
  # The spread over training seeds: the shipped recipe with other seeds.
  for seed in $spread; do
    name="$folder-scalars-regression-seed$seed"
    model="$work/model_$name.json"
    [ -f "$model" ] || "$python" scripts/train_cost_to_go.py --data "$work/$folder" --out "$model" \
      --loss regression --inputs scalars --epochs 25 --seed "$seed" \
      > "$work/train_$name.json" 2> "$work/train_$name.log"
    stamp "trained $name: $(cat "$work/train_$name.json")"
    models+=("$name")
  done
done
# More data at the same number of gradient steps: the more-decisions arm with
# batches as many times larger as it has maps (2 epochs at most), seeds 1 2 3.
if [ "$more" -gt 0 ]; then
  batch=$(( 256 * more / maps ))
  for seed in 1 2 3; do
    name="k1x$more-scalars-regression-batch$batch-seed$seed"
    model="$work/model_$name.json"
    [ -f "$model" ] || "$python" scripts/train_cost_to_go.py --data "$work/k1x$more" --out "$model" \
      --loss regression --inputs scalars --epochs 2 --batch "$batch" --seed "$seed" \
      > "$work/train_$name.json" 2> "$work/train_$name.log"
    stamp "trained $name: $(cat "$work/train_$name.json")"
    models+=("$name")
  done
fi

specs=("shipped=models/cost_to_go.json")
for name in "${models[@]}"; do specs+=("$name=$work/model_$name.json"); done
"$python" scripts/ctg_regret.py --data "$work/k$seeds" "${specs[@]}" > "$work/regret_k$seeds.json"
"$python" scripts/ctg_regret.py --data "$work/k1" "${specs[@]}" > "$work/regret_k1.json"
stamp "validation regret on the k$seeds labels: $(cat "$work/regret_k$seeds.json")"

# Development experiments: the baselines once, every model as its own planner.
# "dev24" is configs/beyond_dev_learned.toml's map set (24 maps per size);
# "devN" the same set with SCOUT_DEV_MAPS maps per size (its first 24 are
# dev24's), for tighter intervals.
evaluate() {  # maps per size, label
  local count=$1 label=$2 config="$work/$2.toml" s
  sed '/^\[\[planners\]\]$/,$d' configs/beyond_dev_learned.toml |
    sed "s/^count = 24$/count = $count/" > "$config"
  printf '%s\n' '[[planners]]' 'name = "cu-1:15"' 'planner = "cost-utility"' '' \
    '[[planners]]' 'name = "nearest"' 'planner = "nearest"' 'baseline = "cu-1:15"' >> "$config"
  local name path
  for spec in "shipped=models/cost_to_go.json" "${models[@]/%/=}"; do
    name=${spec%%=*}
    path=${spec#*=}
    [ -n "$path" ] || path="$work/model_$name.json"
    printf '\n[[planners]]\nname = "%s"\nplanner = "learned"\nmodel = "%s"\nbaseline = "cu-1:15"\n' \
      "$name" "$(realpath "$path")" >> "$config"
  done
  s=$(date +%s)
  "$scout" experiment run "$config" --db "$work/$label.sqlite" --jobs "$jobs" --extend \
    --progress none > /dev/null
  stamp "development experiment $label ($count maps per size): $(( $(date +%s) - s )) s wall here"
  "$scout" experiment report --db "$work/$label.sqlite" --out "$work/$label" --no-plots -q
  "$scout" experiment report --db "$work/$label.sqlite" --out "$work/${label}_vs_shipped" \
    --baseline shipped --no-plots -q
  "$python" scripts/label_noise_table.py "$work" "$label" | tee "$work/$label.md"
}
evaluate 24 dev24
evaluate "${SCOUT_DEV_MAPS:-96}" "dev${SCOUT_DEV_MAPS:-96}"
stamp "done"
