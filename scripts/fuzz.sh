#!/usr/bin/env bash
# Runs libFuzzer targets one after another (make fuzz; fuzz/README.md).
#   scripts/fuzz.sh BUILD_DIR SECONDS TIMEOUT_S RSS_MB TARGET...
# Each target starts from a copy of fuzz/corpus/TARGET (new inputs go to the
# copy in BUILD_DIR/fuzz-corpus), logs to BUILD_DIR/fuzz-logs/TARGET.log and
# writes any crashing, hanging or out-of-memory input to
# BUILD_DIR/fuzz-artifacts/TARGET/. Fails when any target found something.
set -uo pipefail
cd "$(dirname "$0")/.."
build=$1 seconds=$2 timeout=$3 rss=$4
shift 4
failed=()
for t in "$@"; do
  bin="$build/fuzz/fuzz_$t"
  work="$build/fuzz-corpus/$t"
  art="$build/fuzz-artifacts/$t"
  log="$build/fuzz-logs/$t.log"
  mkdir -p "$work" "$art" "$(dirname "$log")"
  cp -n fuzz/corpus/"$t"/* "$work"/ 2>/dev/null || true
  echo "fuzz: $t for $seconds s"
  "$bin" -max_total_time="$seconds" -timeout="$timeout" -rss_limit_mb="$rss" \
    -print_final_stats=1 -artifact_prefix="$art/" "$work" >"$log" 2>&1
  rc=$?
  stats=$(grep -E '^#[0-9]+.*(DONE|pulse|NEW|REDUCE)' "$log" | tail -1)
  runs=$(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}')
  echo "fuzz: $t: exit $rc, ${runs:-?} inputs; last: $stats"
  if [ $rc -ne 0 ]; then
    failed+=("$t")
    grep -E 'ERROR|SUMMARY|Test unit written|terminate|what\(\)' "$log" | head -5
  fi
done
if [ ${#failed[@]} -ne 0 ]; then
  echo "fuzz: FAILED: ${failed[*]} (logs in $build/fuzz-logs, inputs in $build/fuzz-artifacts)"
  exit 1
fi
echo "fuzz: all ${#} targets ran $seconds s without a finding"
