#!/usr/bin/env bash
# Where a decision's time goes: runs one `scout run` under perf (call graphs by
# DWARF), keeps the samples taken inside a planner's decide(), and prints the
# functions they were in (self time), as shares of the decisions' samples.
# Usage: bench/decision_profile.sh SCOUT_BINARY [scout run options...]
#   e.g. bench/decision_profile.sh build/scout --map ../shared/data/dungeon/train/103.png \
#        --sensor laser --range 80 --beams 720 --planner cost-utility
set -euo pipefail
scout=${1:?usage: bench/decision_profile.sh SCOUT_BINARY [scout run options...]}
shift
data=$(mktemp -d)
trap 'rm -rf "$data"' EXIT
perf record -q --call-graph dwarf,16384 -F 1500 -o "$data/perf.data" \
  "$scout" run --no-gif -q "$@" >/dev/null 2>&1
perf script -i "$data/perf.data" 2>/dev/null | /usr/bin/python3 -c '
import collections, re, sys

def symbol(frame):
    # "  addr name+0xoff (object)": the name, without offset and arguments.
    if "[kernel.kallsyms]" in frame:
        return "(kernel: page faults of fresh memory)"
    m = re.match(r"\s*[0-9a-f]+ (.*?)(\+0x[0-9a-f]+)? \(", frame)
    name = m.group(1) if m else frame.strip()
    return re.sub(r"\(.*", "", name)

total = 0
inside = collections.Counter()
for sample in sys.stdin.read().split("\n\n"):
    frames = [f for f in sample.splitlines()[1:] if f.strip()]
    if not frames:
        continue
    total += 1
    names = [symbol(f) for f in frames]
    if not any(n.endswith("::decide") for n in names):
        continue
    inside[names[0]] += 1
decisions = sum(inside.values())
print(f"{decisions} of {total} samples inside decide() ({100 * decisions / max(total, 1):.0f} %)")
print("| function (self) | share of decision time |")
print("|---|---:|")
shown = 0
for name, n in inside.most_common():
    if n / decisions < 0.02 and shown >= 5:
        break
    print(f"| `{name}` | {100 * n / decisions:.1f} % |")
    shown += 1
'
