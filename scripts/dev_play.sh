# Sourced by the issue-9 experiment scripts (rooms_label_noise_experiment.sh,
# more_data_experiment.sh): the pieces of a development play config, every
# planner with one episode per map and S against cost-utility 1:15, and the
# report rows they print. Each function writes TOML (or rows) to stdout.
# Needs $scout (the scout binary).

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
