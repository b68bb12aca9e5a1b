#!/usr/bin/env bash
# Proof that a change left behaviour alone, within a tolerance: runs every shipped config
# (configs/*.yaml) and every shipped sweep (configs/sweeps/*.yaml, with --keep-logs) with two
# vmsim binaries and compares, number by number (scripts/compare_outputs.py):
#   runs:   log.csv and summary.json
#   sweeps: results.csv, report.md, and each run's log.csv and summary.json
# Two numbers agree when |a - b| <= max(1e-12, 1e-9 max(|a|, |b|)); text must be equal;
# wall_time_s and vmsim_version are ignored (they differ between runs / builds). The exit
# status of every command must be the same.
# --allow-added: the new outputs may carry columns and keys the old ones lack (a feature that
# adds outputs); everything the old ones had must still agree.
# Usage: scripts/check-outputs-agree.sh [--allow-added] OLD_VMSIM NEW_VMSIM
# Exit 0 when everything agrees, 1 on any disagreement (each one printed), 2 on bad use.
set -uo pipefail
added=""
if [[ $# -ge 1 && $1 == --allow-added ]]; then
  added="--allow-added"
  shift
fi
if [[ $# -ne 2 || ! -x "$1" || ! -x "$2" ]]; then
  echo "usage: $0 [--allow-added] OLD_VMSIM NEW_VMSIM (both executable)" >&2
  exit 2
fi
old=$(realpath "$1")
new=$(realpath "$2")
compare="python3 $(realpath "$(dirname "$0")")/compare_outputs.py"
cd "$(dirname "$0")/.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
differences=0
compared=0

differ() {
  echo "DIFFERENT: $*"
  differences=$((differences + 1))
}

compare_file() {  # label old_file new_file
  if [[ ! -f $2 || ! -f $3 ]]; then
    [[ -f $2 || -f $3 ]] && differ "$1 exists in only one of the two outputs"
    return
  fi
  compared=$((compared + 1))
  $compare "$2" "$3" $added > "$tmp/d" || differ "$1"
  sed "s|^|$1: |" "$tmp/d" | grep -v ': *$' || true
}

compare_run_dir() {  # label old_dir new_dir
  for f in log.csv summary.json; do compare_file "$1/$f" "$2/$f" "$3/$f"; done
}

for cfg in configs/*.yaml; do
  name=$(basename "$cfg" .yaml)
  "$old" run "$cfg" --out "$tmp/old/$name" -q > "$tmp/old_$name.txt" 2>&1; rc_old=$?
  "$new" run "$cfg" --out "$tmp/new/$name" -q > "$tmp/new_$name.txt" 2>&1; rc_new=$?
  [[ $rc_old == "$rc_new" ]] || differ "$cfg: exit status $rc_old (old) vs $rc_new (new)"
  compare_run_dir "$name" "$tmp/old/$name" "$tmp/new/$name"
  echo "run   $name: exit $rc_new"
done

for sweep in configs/sweeps/*.yaml; do
  name=$(basename "$sweep" .yaml)
  "$old" sweep "$sweep" --out "$tmp/old/sweep_$name" --keep-logs --no-plot -q > /dev/null 2>&1; rc_old=$?
  "$new" sweep "$sweep" --out "$tmp/new/sweep_$name" --keep-logs --no-plot -q > /dev/null 2>&1; rc_new=$?
  [[ $rc_old == "$rc_new" ]] || differ "$sweep: exit status $rc_old (old) vs $rc_new (new)"
  for f in results.csv report.md; do
    compare_file "sweep $name/$f" "$tmp/old/sweep_$name/$f" "$tmp/new/sweep_$name/$f"
  done
  runs=0
  for run_dir in "$tmp/old/sweep_$name"/runs/*/; do
    [[ -d $run_dir ]] || continue
    index=$(basename "$run_dir")
    compare_run_dir "sweep $name/runs/$index" "$run_dir" "$tmp/new/sweep_$name/runs/$index"
    runs=$((runs + 1))
  done
  echo "sweep $name: exit $rc_new, $runs runs"
done

echo "$compared files compared, $differences differences (tolerance: 1e-9 relative, 1e-12 absolute)"
[[ $differences == 0 ]]
