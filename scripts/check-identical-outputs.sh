#!/usr/bin/env bash
# Proof that a change left behaviour alone: runs every shipped config (configs/*.yaml) and
# every shipped sweep (configs/sweeps/*.yaml) with two vmsim binaries and compares
#   runs:   log.csv byte for byte, summary.json ignoring only wall_time_s
#   sweeps: results.csv and report.md byte for byte, each run's log.csv (--keep-logs) and
#           summary.json (ignoring wall_time_s)
# summary.json ignores wall_time_s and vmsim_version (they differ between runs / builds).
# With --renamed FILE (a change that renamed or added columns on purpose, e.g.
# scripts/renames-issue13.txt): every column of the old log.csv, renamed by FILE, must be in
# the new one with the same text in every row (added columns are listed), every summary.json
# key of the old output must have the same value (added keys are listed), and results.csv may
# read '' where the old one read 'nan' (scripts/compare_shared_columns.py, python3).
# A file that differs is followed by how far apart it is: per log.csv column (or summary.json
# key) the largest absolute and relative difference (scripts/numeric_differences.py).
# Usage: scripts/check-identical-outputs.sh [--renamed FILE] OLD_VMSIM NEW_VMSIM
# Exit 0 when everything is identical, 1 on any difference (each one printed), 2 on bad use.
set -uo pipefail
renamed=""
if [[ $# -ge 1 && $1 == --renamed ]]; then
  [[ $# -ge 2 && -f $2 ]] || { echo "$0: --renamed needs a file" >&2; exit 2; }
  renamed=$(realpath "$2")
  shift 2
fi
if [[ $# -ne 2 || ! -x "$1" || ! -x "$2" ]]; then
  echo "usage: $0 [--renamed FILE] OLD_VMSIM NEW_VMSIM (both executable)" >&2
  exit 2
fi
old=$(realpath "$1")
new=$(realpath "$2")
shared="python3 $(realpath "$(dirname "$0")")/compare_shared_columns.py"
numeric="python3 $(realpath "$(dirname "$0")")/numeric_differences.py"
cd "$(dirname "$0")/.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
differences=0
compared=0

differ() {
  echo "DIFFERENT: $*"
  differences=$((differences + 1))
}

# summary.json without its wall_time_s and vmsim_version lines (the machine's, the build's).
without_wall_time() { grep -v -e '"wall_time_s":' -e '"vmsim_version":' "$1"; }

compare_run_dir() {  # label old_dir new_dir
  local label=$1 a=$2 b=$3
  for f in log.csv summary.json; do
    if [[ ! -f $a/$f || ! -f $b/$f ]]; then
      [[ -f $a/$f || -f $b/$f ]] && differ "$label/$f exists in only one of the two outputs"
      continue
    fi
    compared=$((compared + 1))
    if [[ -n $renamed ]]; then
      local kind=summary
      [[ $f == log.csv ]] && kind=log
      $shared $kind "$a/$f" "$b/$f" "$renamed" > "$tmp/d" || differ "$label/$f"
      # The lists of renamed/added names once per config, not for every run of a sweep.
      if [[ $label == sweep* ]]; then
        grep -v -e '^  renamed:' -e '^  added:' -e '^  summary added:' "$tmp/d"
      else
        cat "$tmp/d"
      fi
    elif [[ $f == log.csv ]]; then
      cmp -s "$a/$f" "$b/$f" || { differ "$label/log.csv"; $numeric "$a/$f" "$b/$f" | head -40; }
    else
      diff <(without_wall_time "$a/$f") <(without_wall_time "$b/$f") > "$tmp/d" ||
        { differ "$label/summary.json"; $numeric "$a/$f" "$b/$f" | head -20; }
    fi
  done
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
    a=$tmp/old/sweep_$name/$f b=$tmp/new/sweep_$name/$f
    if [[ ! -f $a || ! -f $b ]]; then differ "sweep $name/$f missing"; continue; fi
    compared=$((compared + 1))
    if [[ -n $renamed && $f == results.csv ]]; then
      $shared results "$a" "$b" || differ "sweep $name/$f"
    else
      cmp -s "$a" "$b" || { differ "sweep $name/$f"; diff "$a" "$b" | head -10; }
    fi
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

echo "$compared files compared, $differences differences"
[[ $differences == 0 ]]
