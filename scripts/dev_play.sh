# Sourced by the issue-9 experiment scripts (rooms_label_noise_experiment.sh,
# more_data_experiment.sh, training_steps_experiment.sh): the models they
# train, the pieces of a development play config, every planner with one
# episode per map and S against cost-utility 1:15, and the report rows they
# print. The play functions write TOML (or rows) to stdout. Needs $scout (the
# scout binary), and for training $python and $work.

# Trains a regression model on the datasets (folders in $work) with three
# seeds, per-dataset scale, the last epoch kept, and averages them into
# $work/NAME.json; members and the average are made only when missing.
train_ensemble() {  # name, inputs, epochs, batch, datasets...
  local name=$1 inputs=$2 epochs=$3 batch=$4
  shift 4
  local data=() members=()
  for d in "$@"; do data+=("$work/$d"); done
  for seed in 1 2 3; do
    local out="$work/${name}_s$seed.json"
    [ -f "$out" ] || "$python" scripts/train_cost_to_go.py --data "${data[@]}" --out "$out" \
      --loss regression --inputs "$inputs" --epochs "$epochs" --batch "$batch" --select last \
      --scale per-dataset --seed "$seed" > /dev/null 2> "$work/train_${name}_s$seed.log"
    members+=("$out")
  done
  [ -f "$work/$name.json" ] ||
    "$python" scripts/ensemble_cost_to_go.py --out "$work/$name.json" "${members[@]}" > /dev/null
}

# The config's head: its name.
play_header() {  # name
  printf 'name = "%s"\nepisodes = 1\nstart = "per-map"\n' "$1"
}

play_map_set() {  # name, base seed, generator, sizes ("50, 100"), maps per side
  printf '\n[[map_sets]]\nname = "%s"\nbase_seed = %s\ngenerator = "%s"\n' "$1" "$2" "$3"
  printf 'sizes = [%s]\ncount = %s\n' "$4" "$5"
}

# Cost-utility 1:15 (the baseline) and the nearest frontier.
play_classic_planners() {
  printf '\n[[planners]]\nname = "cu-1:15"\nplanner = "cost-utility"\n'
  printf '\n[[planners]]\nname = "nearest"\nplanner = "nearest"\nbaseline = "cu-1:15"\n'
}

# The learned planner with a model file, as configs/beyond.toml plays it.
play_learned() {  # name, model file
  printf '\n[[planners]]\nname = "%s"\nplanner = "learned"\nmodel = "%s"\n' "$1" "$2"
  printf 'N = 30\nk = 24\nbaseline = "cu-1:15"\n'
}

# Runs a config into its database (resuming) and prints "family side planner S
# value [interval]" for the rows whose family matches FAMILIES and whose
# planner matches PLANNERS, against BASELINE (a planner's name, or "" for each
# row's own baseline).
play_rows() {  # config, database, report folder, baseline, families regex, planners regex, label
  local config=$1 db=$2 out=$3 baseline=$4 families=$5 planners=$6 label=$7
  "$scout" experiment run "$config" --db "$db" --progress none > /dev/null
  local args=()
  [ -n "$baseline" ] && args=(--baseline "$baseline")
  "$scout" experiment report --db "$db" "${args[@]}" --out "$out" 2> /dev/null |
    grep -E "^\\| ($families) " |
    awk -F'|' -v planners="$planners" -v label="$label" \
      '$4 ~ planners {print $2 $3 $4 " " label " " $16 $17}'
}
