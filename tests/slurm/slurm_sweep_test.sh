#!/usr/bin/env bash
# A sharded sweep on a real Slurm: starts munged, slurmctld and slurmd on localhost (no
# systemd; every file, socket and port of its own, in a temporary directory; one node,
# select/cons_tres), submits docs/sweep.md's array job script exactly as the docs print it
# (4 shards of configs/sweeps/uvms_weights.yaml) and its merge job, and checks:
#   1. the merged results.csv, report.md and sweep.json equal the unsharded sweep's byte for byte;
#   2. a shard cancelled with scancel while it runs, then requeued (scontrol requeue), resumes
#      from its progress.csv and the merge still equals the unsharded sweep byte for byte.
# Exit 0 pass, 1 fail, 77 skipped (CTest SKIP_RETURN_CODE) with the reason when Slurm or munge
# is not installed or the daemons cannot start (not root, no hostname...). Every wait is bounded.
#   tests/slurm/slurm_sweep_test.sh BUILD/vmsim
set -uo pipefail

repo="$(cd "$(dirname "$0")/../.." && pwd)"
vmsim="$(readlink -f "${1:-$repo/build/vmsim}")"
skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAILED: $*"; dump_logs; exit 1; }

for tool in munged slurmctld slurmd sbatch squeue scontrol scancel; do
  command -v "$tool" >/dev/null || [ -x "/usr/sbin/$tool" ] || skip "'$tool' not installed (Debian packages slurm-wlm and munge; scripts/install-deps.sh)"
done
export PATH="$PATH:/usr/sbin"
[ "$(id -u)" -eq 0 ] || skip "needs root to run slurmd (it starts jobs as their user)"
[ -x "$vmsim" ] || fail "no vmsim binary at $vmsim"

T="$(mktemp -d /tmp/vmsim_slurm.XXXXXX)"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null
  done
  rm -rf "$T"
}
trap cleanup EXIT
dump_logs() {
  for f in "$T"/slurmctld.log "$T"/slurmd.log "$T"/munged.log "$T"/work*/slurm-*.out; do
    [ -f "$f" ] && { echo "---- $f (tail)"; tail -n 25 "$f"; }
  done
}

# --- munge: its own key, socket and files -------------------------------------------------
mkdir -p "$T/munge" && chmod 700 "$T/munge"
head -c 1024 /dev/urandom >"$T/munge/munge.key" && chmod 400 "$T/munge/munge.key"
sock="$T/munge/munge.socket"
munged --force --foreground --socket="$sock" --key-file="$T/munge/munge.key" \
  --pid-file="$T/munge/munged.pid" --log-file="$T/munged.log" --seed-file="$T/munge/seed" \
  >"$T/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 100); do [ -S "$sock" ] && break; sleep 0.1; done
[ -S "$sock" ] || { cat "$T/munged.out"; skip "munged did not start (see above)"; }

# --- slurm.conf: one node (this host), ports of our own -------------------------------------
host="$(hostname -s 2>/dev/null || hostname)"
[ -n "$host" ] || skip "no hostname"
base=$(( 20000 + ($$ % 20000) ))
mkdir -p "$T/state" "$T/spool" "$T/work"
cat >"$T/slurm.conf" <<EOF
ClusterName=vmsimtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$base
SlurmdPort=$((base + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$sock
CredType=cred/munge
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
SwitchType=switch/none
MpiDefault=none
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
JobRequeue=1
KillWait=10
MinJobAge=600
SlurmdParameters=config_overrides
NodeName=$host NodeAddr=127.0.0.1 CPUs=8 Sockets=1 CoresPerSocket=8 ThreadsPerCore=1 RealMemory=2000 State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
EOF
export SLURM_CONF="$T/slurm.conf"
slurmctld -D -i -f "$SLURM_CONF" >"$T/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -N "$host" -f "$SLURM_CONF" >"$T/slurmd.out" 2>&1 &
pids+=($!)
ready=0
for _ in $(seq 150); do
  if sinfo -h -o '%T' 2>/dev/null | grep -qE '^(idle|mixed|allocated)'; then ready=1; break; fi
  sleep 0.2
done
if [ "$ready" -ne 1 ]; then
  cat "$T/slurmctld.out" "$T/slurmd.out"; dump_logs
  skip "slurmctld/slurmd did not bring up an idle node within 30 s (see the logs above)"
fi
echo "slurm up: node $host, ports $base/$((base + 1)), $(sinfo -h -o '%c CPUs %T')"

# --- the work directory: the checkout's build/vmsim, configs and models ------------------------
cd "$T/work"
mkdir -p build && ln -s "$vmsim" build/vmsim
ln -s "$repo/configs" configs
ln -s "$repo/mjcf" mjcf
# docs/sweep.md's two ```bash blocks after "**Slurm**": the array script and the submit lines.
awk '/^\*\*Slurm\*\*/{on=1} on && /^```bash$/{n++; grab=1; next} grab && /^```$/{grab=0; if (n==2) exit; next}
     grab && n==1 {print > "shards.sh"} grab && n==2 {print > "submit.sh"}' "$repo/docs/sweep.md"
[ -s shards.sh ] && [ -s submit.sh ] || fail "docs/sweep.md has no Slurm script block"
grep -q -- '--shard "$SLURM_ARRAY_TASK_ID/$N"' shards.sh || fail "the documented script does not shard by SLURM_ARRAY_TASK_ID"
sweep=$(grep -o 'configs/sweeps/[a-z_]*\.yaml' shards.sh | head -1)
name=$(basename "$sweep" .yaml)
echo "documented script: $(grep -c . shards.sh) lines, sweep $sweep"

# Waits (at most $2 s) until no job of the ids in $1 is pending or running.
wait_jobs() {
  local ids="$1" limit="$2" t=0
  while [ "$t" -lt "$limit" ]; do
    [ -z "$(squeue -h -j "$ids" -t PD,R,CG,CF,RQ,S 2>/dev/null)" ] && return 0
    sleep 1; t=$((t + 1))
  done
  squeue -j "$ids"; return 1
}

compare() {  # $1 label: merged outputs against the unsharded reference
  for f in results.csv report.md sweep.json; do
    cmp "ref/$f" "out/sweeps/$name/$f" || fail "$1: merged $f differs from the unsharded sweep's"
  done
  echo "$1: merged results.csv, report.md, sweep.json equal the unsharded sweep's"
}

# --- the reference: the unsharded sweep, same sweep path -------------------------------------
timeout 600 ./build/vmsim sweep "$sweep" -q --keep-logs --jobs 2 --out ref >ref.log 2>&1 \
  || { cat ref.log; fail "the unsharded sweep failed"; }

# --- 1. the documented submission, as printed ---------------------------------------------
timeout 60 bash -euo pipefail -c "$(cat submit.sh); echo \$jid > array.jid" \
  >submit.out 2>&1 || { cat submit.out; fail "the documented sbatch lines failed"; }
jid=$(cat array.jid)
merge_jid=$(tail -n 1 submit.out)
[ -n "$merge_jid" ] || merge_jid=$(squeue -h -o '%i %j' | awk '$2=="wrap"{print $1}' | head -1)
wait_jobs "$jid" 900 || fail "the array job did not finish within 900 s"
wait_jobs "$merge_jid" 300 || fail "the merge job did not finish within 300 s"
for i in 0 1 2 3; do
  st=$(scontrol show job "${jid}_$i" 2>/dev/null | grep -o 'JobState=[A-Z]*' | head -1)
  [ "$st" = "JobState=COMPLETED" ] || { cat slurm-"${jid}_$i".out 2>/dev/null; fail "shard $i ended $st"; }
done
compare "4 shards under Slurm"
cd "$T"

# --- 2. a running shard cancelled with scancel, requeued, resumed ------------------------------
# The same script in a second work directory whose sweep file runs 40 s per run instead of
# 10 s (the shipped shards finish in about a second: too quick to cancel one mid-run).
mkdir -p "$T/work2/build" && cd "$T/work2"
ln -s "$vmsim" build/vmsim
ln -s "$repo/mjcf" mjcf
cp -r "$repo/configs" configs
printf 'set:\n  sim.duration: 40    # s (the Slurm cancel test)\n' >>"$sweep"
cp ../work/shards.sh .
timeout 900 ./build/vmsim sweep "$sweep" -q --keep-logs --jobs 2 --out ref >ref.log 2>&1 \
  || { cat ref.log; fail "the unsharded 40 s sweep failed"; }
jid=$(sbatch --parsable shards.sh) || fail "sbatch failed"
shard0="out/sweeps/$name.shard0"
hit=0
for _ in $(seq 1200); do  # at most 120 s for shard 0 to journal its first finished run
  if [ -f "$shard0/progress.csv" ] && [ "$(wc -l <"$shard0/progress.csv")" -ge 2 ]; then hit=1; break; fi
  [ -f "$shard0/results.csv" ] && break
  sleep 0.1
done
state_before=$(scontrol show job "${jid}_0" | grep -o 'JobState=[A-Z]*' | head -1)
scancel "${jid}_0" || fail "scancel failed"
for _ in $(seq 300); do
  st=$(scontrol show job "${jid}_0" | grep -o 'JobState=[A-Z]*' | head -1)
  case "$st" in JobState=RUNNING|JobState=COMPLETING|JobState=PENDING) sleep 0.1 ;; *) break ;; esac
done
echo "shard 0: $state_before with $( [ -f "$shard0/progress.csv" ] && echo $(( $(wc -l <"$shard0/progress.csv") - 1 )) || echo 0) runs journaled when cancelled; now $st"
if [ "$hit" -eq 1 ] && [ "$st" = "JobState=CANCELLED" ]; then
  # The job reads CANCELLED as soon as scancel signals it; a shard whose last run ended just
  # then completes (sweep.json complete, its journal removed: nothing is left to resume).
  # Wait for vmsim to exit before looking.
  for _ in $(seq 300); do pgrep -f -- "--out out/sweeps/$name.shard0" >/dev/null || break; sleep 0.1; done
  if [ ! -f "$shard0/progress.csv" ]; then
    if grep -q '"complete": true' "$shard0/sweep.json" 2>/dev/null; then
      echo "note: shard 0 completed its last run as scancel reached it; the requeue below reruns a finished shard"
    else
      ls -la "$shard0" >&2; cat "$shard0/sweep.json" >&2 2>/dev/null; cat slurm-"${jid}_0".out >&2 2>/dev/null
      fail "the cancelled shard left no progress.csv to resume from"
    fi
  fi
else
  echo "note: shard 0 finished before scancel reached it; the requeue below reruns a finished shard"
fi
scontrol requeue "${jid}_0" || fail "scontrol requeue failed"
scontrol update JobId="${jid}_0" StartTime=now >/dev/null 2>&1  # no requeue back-off delay
wait_jobs "$jid" 900 || fail "the requeued array did not finish within 900 s"
st=$(scontrol show job "${jid}_0" | grep -o 'JobState=[A-Z]*' | head -1)
[ "$st" = "JobState=COMPLETED" ] || fail "requeued shard 0 ended $st"
timeout 120 ./build/vmsim merge out/sweeps/"$name".shard{0,1,2,3} --out "out/sweeps/$name" >merge.log 2>&1 \
  || { cat merge.log; fail "merge after the requeue failed"; }
compare "after scancel + requeue"
echo "PASSED"
