#!/usr/bin/env bash
# Instructions of a run's control loop, counted by callgrind (deterministic, unlike the timed
# `vmsim bench` on a shared machine): MuJoCo's physics (mj_step1 + mj_step2, inclusive)
# against everything the loop runs on the control thread (runExperiment's callees called more
# than twice: the steps, the ticks, the log rows; set-up and end left out). The share
# physics / loop is the instruction counterpart of bench's "closed loop / bare" ratio (the
# log's writer thread is not in it). Needs valgrind and python3.
# Usage: scripts/loop-instructions.sh VMSIM CONFIG [--set KEY=VALUE ...]
# e.g.   scripts/loop-instructions.sh ./build/vmsim configs/uvms_task_priority.yaml --set sim.mode=dynamic --set sim.duration=10
set -euo pipefail
if [[ $# -lt 2 || ! -x $1 || ! -f $2 ]]; then
  echo "usage: $0 VMSIM CONFIG [--set KEY=VALUE ...]" >&2
  exit 2
fi
vmsim=$1 config=$2
shift 2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
valgrind --tool=callgrind --callgrind-out-file="$work/cg.out" "$vmsim" run "$config" "$@" --out "$work/run" -q >/dev/null 2>"$work/valgrind.log"
callgrind_annotate --tree=calling --inclusive=yes "$work/cg.out" 2>/dev/null |
  awk '/\*  \?\?\?:vmsim::runExperiment\(/{f=1} f&&/^$/{exit} f' >"$work/tree" || true  # awk's exit: SIGPIPE upstream
callgrind_annotate --inclusive=yes "$work/cg.out" 2>/dev/null >"$work/inclusive"
python3 - "$work" <<'PY'
import re, sys
work = sys.argv[1]
num = lambda s: int(s.replace(',', ''))
tree = open(work + '/tree').read().splitlines()
total, setup, parts = num(tree[0].split()[0]), 0, {}
for line in tree[1:]:
    m = re.match(r'\s*([\d,]+) .*?>\s+\S+:(\S+?)\(.*\((\d[\d,]*)x\)', line)
    if not m:
        continue
    calls, name = num(m.group(3)), m.group(2)
    if calls <= 2:  # set-up and the end (config.effective.yaml, summary.json)
        setup += num(m.group(1))
    else:
        parts[name] = parts.get(name, 0) + num(m.group(1))
inclusive = open(work + '/inclusive').read()
def inc(fn):
    m = re.search(r'^\s*([\d,]+) \([^)]*\)\s+\?\?\?:' + re.escape(fn) + r'\s', inclusive, re.M)
    return num(m.group(1)) if m else 0
physics, loop = inc('mj_step1') + inc('mj_step2'), total - setup
print(f"loop {loop/1e6:.1f} M instructions, physics {physics/1e6:.1f} M, the rest {(loop-physics)/1e6:.1f} M: physics / loop = {physics/loop:.3f}")
for name, v in sorted(parts.items(), key=lambda x: -x[1])[:6]:
    print(f"  {name:32s} {v/1e6:9.2f} M")
PY
