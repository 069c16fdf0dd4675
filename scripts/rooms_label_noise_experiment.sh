#!/usr/bin/env bash
# Issue 9, training and development seeds only: how noisy the cost-to-go
# labels of rooms maps are, and whether the shipped recipe gains from rooms
# labels averaged over four rollouts (docs/notebook/learned-planner.md, "Rooms labels: four
# rollouts"). Reproduces the rows of its table:
#
#   data    cost-utility 1:15 collects on training maps, every 2nd decision:
#           48 rectangles maps of 50 x 50 (base seed 92000001, one rollout
#           seed: the shipped model's set), and 48 rooms maps of 50 x 50
#           (92000101) labelled with one rollout (rooms_k1, the shipped set)
#           and with four (rooms_k4; common random numbers, and rollout m does
#           not depend on the count, so rooms_k1's label is the first of four);
#           and 48 maze maps of 50 x 50 (92000201, one rollout seed)
#   noise   one rollout's noise from the two labellings of the same
#           candidates: var(c1 - c4) = (3/4) s^2 for the centred labels
#   models  the shipped recipe (regression on the decision features and the
#           unknown share, per-dataset scale, 2 epochs, seeds 1 .. 3 averaged)
#           on rectangles + rooms_k1 (the shipped model again) and on
#           rectangles + rooms_k4, the same on rooms_k4 with 5 epochs, and on
#           rectangles + rooms_k1 + mazes
#   play    development maps, one episode per map, N = 30, k = 24, S against
#           cost-utility 1:15: rooms (base seed 62000002) and rectangles
#           (62000001) at 50, 100 and 150, 24 and 32 maps per side, and mazes
#           (62000003) at 50 and 100, 24 maps per side; and every model against
#           the nearest frontier on rooms and mazes
#
# Every step resumes: datasets keep their finished maps, models are trained
# only when missing, the experiment skips finished episodes.
#
# Usage: scripts/rooms_label_noise_experiment.sh BUILD_DIR [WORK]
set -euo pipefail
build=$(realpath "${1:?usage: scripts/rooms_label_noise_experiment.sh BUILD_DIR [WORK]}")
work=$(realpath -m "${2:-$build/rooms-label-noise}")
scout="$build/scout"
python=/usr/bin/python3
cd "$(dirname "$0")/.."  # for scripts/*.py; the paths above are absolute
source scripts/dev_play.sh
mkdir -p "$work"
t0=$(date +%s)

"$scout" dataset --label cost-to-go --planner cost-utility --size 50 --maps 48 --every 2 \
  --base-seed 92000001 --out "$work/rect_50" -q
for seeds in 1 4; do
  "$scout" dataset --label cost-to-go --planner cost-utility --generator rooms --size 50 \
    --maps 48 --every 2 --base-seed 92000101 --rollout-seeds "$seeds" \
    --out "$work/rooms_k$seeds" -q
done
"$scout" dataset --label cost-to-go --planner cost-utility --generator maze --size 50 \
  --maps 48 --every 2 --base-seed 92000201 --out "$work/maze_50" -q
echo "datasets: $(($(date +%s) - t0)) s"

# One rollout's noise, and how well the shipped model's prediction (centred
# per decision, computed here in float64) follows either labelling.
"$python" - "$work/rooms_k1" "$work/rooms_k4" models/cost_to_go.json << 'EOF'
import json
import sys
import numpy as np
k1, k4 = (np.load(f"{d}/centred.npy").astype(np.float64) for d in sys.argv[1:3])
features = np.load(f"{sys.argv[1]}/features.npy")
assert np.array_equal(features, np.load(f"{sys.argv[2]}/features.npy"))
noise = np.var(k1 - k4) * 4 / 3
print(f"rooms labels: centred sd {k1.std():.1f} steps (one rollout), {k4.std():.1f} (four);"
      f" one rollout's noise sd {np.sqrt(noise):.1f} = {100 * noise / k1.var():.1f} % of the"
      f" variance; correlation of the two labellings {np.corrcoef(k1, k4)[0, 1]:.3f}")
model = json.load(open(sys.argv[3]))
x = (features - np.array(model["input_mean"])) / np.array(model["input_std"])
for i, layer in enumerate(model["layers"]):
    x = x @ np.array(layer["weight"]).T + np.array(layer["bias"])
    if i + 1 < len(model["layers"]):
        x = np.maximum(x, 0)
decision = np.load(f"{sys.argv[1]}/map_ids.npy").astype(np.int64) * 2**32 + np.load(
    f"{sys.argv[1]}/decision_ids.npy")
_, group = np.unique(decision, return_inverse=True)
p = x[:, 0]
p = p - (np.bincount(group, p) / np.bincount(group))[group]
print(f"shipped model: correlation with the one-rollout labels {np.corrcoef(p, k1)[0, 1]:.3f},"
      f" with the four-rollout labels {np.corrcoef(p, k4)[0, 1]:.3f}; a prediction of the"
      f" rollouts' mean would reach {np.sqrt(1 - noise / k1.var()):.3f} with one rollout")
EOF

train_ensemble rooms_k1 decision,6 2 256 rect_50 rooms_k1
train_ensemble rooms_k4 decision,6 2 256 rect_50 rooms_k4
train_ensemble rooms_k4_e5 decision,6 5 256 rect_50 rooms_k4
train_ensemble maze_mix decision,6 2 256 rect_50 rooms_k1 maze_50

{
  play_header "issue 9: rooms labels from four rollouts (development maps)"
  play_map_set rooms 62000002 rooms "50, 100, 150" 24
  play_map_set rect 62000001 rectangles "50, 100, 150" 32
  play_map_set maze 62000003 maze "50, 100" 24
  play_classic_planners
  for m in rooms_k1 rooms_k4 rooms_k4_e5 maze_mix; do play_learned "$m" "$work/$m.json"; done
} > "$work/play.toml"
play_rows "$work/play.toml" "$work/play.sqlite" "$work/play" "" "rooms|rect|maze" \
  '^ (nearest|rooms_k|maze_mix)' S
play_rows "$work/play.toml" "$work/play.sqlite" "$work/play-vs-nearest" nearest "rooms|maze" \
  'rooms_k|maze_mix' "vs nearest"
echo "rooms_label_noise_experiment: $(($(date +%s) - t0)) s in all"
