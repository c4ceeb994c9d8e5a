#!/usr/bin/env bash
# A sharded `boomsim envelope` on a real one-node Slurm cluster started for the test, and
# its merge against a one-process run (shared/design/slurm-test.md has the traps).
#
#   scripts/slurm/test_cluster.sh WORKDIR SHARDS [envelope options...]
#
# Starts a private munged, slurmctld and slurmd (config and state under WORKDIR; stopped by
# their PIDs on exit), submits scripts/slurm/envelope.sbatch as an array of SHARDS tasks and
# scripts/slurm/merge.sbatch depending on it (sbatch --wait under a timeout), checks every
# job's state and that the merged envelope.csv, worst.md and reach diagram equal a one-process
# run's byte for byte, and prints the shards' and the one process's computation times.
# Needs root, Debian's slurm-wlm and munge (scripts/setup.sh cluster installs them) and a built boomsim.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
W="$(realpath -m "$1")"
SHARDS="$2"
shift 2
BOOMSIM="$ROOT/target/release/boomsim"
[ -x "$BOOMSIM" ] || { echo "test_cluster: $BOOMSIM is missing: run scripts/package.sh" >&2; exit 1; }
rm -rf "$W"
mkdir -p "$W"/munge/key "$W"/munge/run "$W"/munge/lib "$W"/munge/log "$W"/state "$W"/spool "$W"/log
chmod 0755 "$W"
# munged runs as the munge user: every folder above its socket must be searchable by it
d="$W"
while [ "$d" != "/" ]; do
  d="$(dirname "$d")"
  setpriv --reuid=munge --regid=munge --init-groups test -x "$d" || {
    echo "test_cluster: $d is not searchable by the munge user (chmod o+x it, or choose another WORKDIR)" >&2
    exit 1
  }
done
PIDS=()
stop() {
  for ((i = ${#PIDS[@]} - 1; i >= 0; i--)); do
    kill -TERM "${PIDS[$i]}" 2>/dev/null || true
  done
  for pid in "${PIDS[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null || true
  done
}
trap stop EXIT INT TERM

# munge: its own key, socket and files under WORKDIR
cp /etc/munge/munge.key "$W/munge/key/munge.key"
chown -R munge:munge "$W/munge"
chmod 0700 "$W/munge/key" && chmod 0400 "$W/munge/key/munge.key" && chmod 0755 "$W/munge" "$W/munge/run"
SOCKET="$W/munge/run/munge.socket"
setpriv --reuid=munge --regid=munge --init-groups /usr/sbin/munged --foreground --origin=127.0.0.1 \
  --key-file="$W/munge/key/munge.key" --socket="$SOCKET" --pid-file="$W/munge/run/munged.pid" \
  --seed-file="$W/munge/lib/munged.seed" --log-file="$W/munge/log/munged.log" 2>"$W/munge/log/munged.err" &
PIDS+=($!)
for _ in $(seq 100); do [ -S "$SOCKET" ] && break; sleep 0.05; done
munge -n -S "$SOCKET" | unmunge -S "$SOCKET" >/dev/null

HOST="$(hostname -s)"
CPUS="$(nproc)"
MEM=$(( $(awk '/MemTotal/ {print int($2 / 1024)}' /proc/meminfo) / 2 ))
cat > "$W/slurm.conf" <<CONF
ClusterName=boomsim-test
SlurmctldHost=$HOST(127.0.0.1)
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$CPUS RealMemory=$MEM State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
AuthType=auth/munge
AuthInfo=socket=$SOCKET
SlurmUser=root
ProctrackType=proctrack/pgid
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
DependencyParameters=kill_invalid_depend
MailProg=/bin/true
StateSaveLocation=$W/state
SlurmdSpoolDir=$W/spool
SlurmctldPidFile=$W/slurmctld.pid
SlurmdPidFile=$W/slurmd.pid
SlurmctldLogFile=$W/log/slurmctld.log
SlurmdLogFile=$W/log/slurmd.log
CONF
export SLURM_CONF="$W/slurm.conf"
slurmctld -D >"$W/log/slurmctld.out" 2>&1 &
PIDS+=($!)
slurmd -D -N "$HOST" >"$W/log/slurmd.out" 2>&1 &
PIDS+=($!)
for _ in $(seq 300); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 0.1
done
sinfo -h -o %T | grep -q idle || { echo "test_cluster: the node did not become idle" >&2; cat "$W"/log/*.log >&2; exit 1; }

# the array (one CPU per task, so the node runs them side by side) and the merge after it
ARRAY=$(sbatch --parsable --array="0-$((SHARDS - 1))" --cpus-per-task=1 -D "$ROOT" \
  -o "$W/log/task_%A_%a.out" --export=ALL,BOOMSIM="$BOOMSIM" \
  "$ROOT/scripts/slurm/envelope.sbatch" "$W/parts" "$@")
timeout 300 sbatch --wait --parsable --dependency="afterok:$ARRAY" -D "$ROOT" -o "$W/log/merge.out" \
  --export=ALL,BOOMSIM="$BOOMSIM" "$ROOT/scripts/slurm/merge.sbatch" "$W/parts" "$W/merged" >/dev/null
DONE=$(scontrol -o show job "$ARRAY" | grep -c "JobState=COMPLETED" || true)
if [ "$DONE" != "$SHARDS" ]; then
  echo "test_cluster: $DONE of $SHARDS array tasks completed" >&2
  scontrol -o show job "$ARRAY" >&2 || true
  cat "$W"/log/task_*.out >&2 || true
  exit 1
fi
[ -f "$W/merged/envelope.csv" ] || { echo "test_cluster: the merge job wrote nothing" >&2; cat "$W/log/merge.out" >&2; exit 1; }

# one process, the same case
"$BOOMSIM" envelope "$@" --out "$W/one" >/dev/null
for f in envelope.csv worst.md reach_diagram.svg reach_diagram.png; do
  cmp "$W/one/$f" "$W/merged/$f" || { echo "test_cluster: $f differs between the shards and one process" >&2; exit 1; }
done
SHARD_SECONDS=$(grep -h '^# seconds = ' "$W"/parts/part-*.csv | awk '{s += $4; if ($4 > m) m = $4} END {printf "%.3f %.3f", s, m}')
ONE=$(grep -o '^[0-9.]* s of computation' "$W/one/report.md" | awk '{print $1}')
echo "test_cluster: $SHARDS shards COMPLETED, merged results equal the one-process run"
echo "test_cluster: computation: shards sum / largest ${SHARD_SECONDS} s, one process ${ONE} s"
