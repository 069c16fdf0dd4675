#!/usr/bin/env bash
# Interleaved repeats of scout run with and without replay.html; prints medians [ms].
# Usage: bench/replay_overhead.sh BUILD/scout REPEATS SCOUT_RUN_ARGS...  (docs/viewer.md)
scout=$1; shift; reps=$1; shift
with=(); without=()
for i in $(seq $reps); do
  for mode in with without; do
    extra=(); [ $mode = without ] && extra=(--no-replay)
    rm -rf /tmp/oh-$mode
    t0=$(date +%s%N)
    "$scout" run "$@" --quiet --out /tmp/oh-$mode "${extra[@]}"
    t1=$(date +%s%N)
    ms=$(( (t1 - t0) / 1000000 ))
    if [ $mode = with ]; then with+=($ms); else without+=($ms); fi
  done
done
median() { printf '%s\n' "$@" | sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
echo "with replay: $(median "${with[@]}") ms, without: $(median "${without[@]}") ms (medians of $reps; $*)"
