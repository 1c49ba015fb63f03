#!/usr/bin/env bash
# The Slurm test of sweeps (issue 24, docs/sweeps.md): brings up a one-node Slurm cluster on
# localhost from Debian's slurm-wlm and munge (its own munged, key, socket, ports, state and
# spool in a temporary folder: nothing of the system's is touched), plans a 30-case sweep,
# emits its sbatch script (sweep emit slurm --count 3), submits the 3-task array and waits for
# it, runs the same plan locally with --count 1, gathers both and requires the two tables to be
# equal row for row and byte for byte. Every daemon it starts is stopped by its PID at the end
# (also on failure or interrupt); it checks that none is left.
#
#   bash scripts/slurm-test.sh          (as root; .ci/run installs the packages and runs it)
#
# Skipped with a message (exit 0) where the packages are missing or it is not root.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
say() { echo "slurm test: $*"; }
for c in slurmctld slurmd sbatch sinfo munged munge unmunge mungekey; do
  if ! command -v "$c" >/dev/null 2>&1; then
    say "SKIPPED: '$c' is not installed (Debian: apt-get install slurm-wlm munge; .ci/run does it)"; exit 0
  fi
done
if [ "$(id -u)" != 0 ]; then say "SKIPPED: needs root (munged runs as the munge user, slurmd as root)"; exit 0; fi
if ! id munge >/dev/null 2>&1; then say "SKIPPED: no 'munge' user (the munge package makes it)"; exit 0; fi

now_ms() { echo $(( $(date +%s%N) / 1000000 )); }
since() { local ms=$(( $(now_ms) - $1 )); printf '%d.%d' $((ms / 1000)) $(( (ms % 1000) / 100 )); }
t0=$(now_ms)
work=$(mktemp -d /tmp/seakeep-slurm.XXXXXX)
chmod 755 "$work"
pids=()
ok=0
cleanup() {
  local rc=$? p
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do
    for _ in $(seq 1 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    if kill -0 "$p" 2>/dev/null; then kill -9 "$p" 2>/dev/null || true; fi
  done
  # slurmd's step daemons are its children; none may outlive it.
  local left
  left=$(ps -eo pid,args | grep -F "$work" | grep -v grep || true)
  if [ -n "$left" ]; then say "processes of the test still running after cleanup:"; echo "$left"; ok=0; fi
  if [ "$ok" = 1 ]; then rm -rf "$work"; else say "logs kept in $work"; [ "$rc" = 0 ] && rc=1; fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# munge: its own key, socket and files, run as the munge user.
# (The key in a folder of its own: munged wants the socket's folder open to all, the key's not.)
mkdir -p "$work/munge" "$work/munge-key"
mungekey --create --keyfile="$work/munge-key/munge.key" --force >/dev/null
chown -R munge:munge "$work/munge" "$work/munge-key"
chmod 755 "$work/munge"
chmod 700 "$work/munge-key"
chmod 400 "$work/munge-key/munge.key"
socket="$work/munge/munge.socket"
su -s /bin/sh munge -c "exec munged --foreground --socket='$socket' --key-file='$work/munge-key/munge.key' --log-file='$work/munge-key/munged.log' --pid-file='$work/munge-key/munged.pid' --seed-file='$work/munge-key/munged.seed'" >"$work/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 1 100); do [ -S "$socket" ] && break; sleep 0.05; done
munge --socket="$socket" -n | unmunge --socket="$socket" >/dev/null || { say "FAILED: munged does not answer on $socket"; exit 1; }

# Free ports for slurmctld and slurmd (not the defaults, which a real cluster may use).
read -r pctl pd < <(node -e "
const net = require('node:net');
const get = () => new Promise((r) => { const s = net.createServer(); s.listen(0, '127.0.0.1', () => { const p = s.address().port; s.close(() => r(p)); }); });
(async () => { const a = await get(); let b = await get(); while (b === a) b = await get(); console.log(a, b); })();")
cpus=$(nproc)
mkdir -p "$work/state" "$work/spool"
conf="$work/slurm.conf"
cat > "$conf" <<EOF
ClusterName=seakeep-test
SlurmctldHost=localhost
SlurmctldPort=$pctl
SlurmdPort=$pd
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
NodeName=localhost CPUs=$cpus RealMemory=1000 State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$conf"
slurmctld -D -f "$conf" >"$work/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -N localhost -f "$conf" >"$work/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 1 200); do
  state=$(sinfo -h -N -o '%t' 2>/dev/null | head -1 || true)
  [ "$state" = idle ] && break
  sleep 0.1
done
if [ "$state" != idle ]; then say "FAILED: the node did not come up (state '$state'); slurmctld.log:"; tail -20 "$work/slurmctld.log" || true; tail -20 "$work/slurmd.log" || true; exit 1; fi
say "cluster up: slurm $(slurmctld -V | cut -d' ' -f2), node localhost idle with $cpus CPUs ($(since "$t0") s)"

# The plan: 30 cases of the moored barge.
cat > "$work/spec.json" <<'EOF'
{ "base": { "preset": "wave-mooring", "set": { "simulation.duration_s": 60 } },
  "vary": { "sea.regular.amplitude_m": { "from": 0.5, "to": 1.0, "step": 0.1 },
            "sea.direction_deg": { "from": 0, "to": 180, "step": 45 } },
  "design": "full-factorial" }
EOF
sim() { node "$root/scripts/simulate.mjs" "$@"; }
sim sweep plan "$work/spec.json" --out "$work/cases.jsonl"
sim sweep emit slurm "$work/cases.jsonl" --count 3 --jobs 1 --results "$work/results-slurm" --time 00:10:00 --out "$work/sweep.sbatch"
t2=$(now_ms)
job=$(timeout 600 sbatch --parsable --wait "$work/sweep.sbatch") || { say "FAILED: the array job failed; its logs:"; tail -n 20 "$work"/results-slurm/logs/* || true; exit 1; }
say "array job $job: 3 tasks done in $(since "$t2") s"
for f in "$work"/results-slurm/logs/*; do echo "  $(basename "$f"): $(tr '\n' ' ' < "$f" | cut -c1-220)"; done
for i in 0 1 2; do
  m="$work/results-slurm/shard-$i-of-3.json"
  [ -f "$m" ] || { say "FAILED: no manifest $m"; exit 1; }
  grep -q '"index_from": "SLURM_ARRAY_TASK_ID"' "$m" || { say "FAILED: $m did not take its index from SLURM_ARRAY_TASK_ID"; exit 1; }
done
sim sweep run "$work/cases.jsonl" --count 1 --index 0 --out "$work/results-local" --quiet
sim sweep gather "$work/results-slurm" --plan "$work/cases.jsonl" --out "$work/slurm.parquet" 2> "$work/gather.err"
cat "$work/gather.err"
sim sweep gather "$work/results-local" --plan "$work/cases.jsonl" --out "$work/local.parquet"
sim sweep gather "$work/results-slurm" --out "$work/slurm.csv"
sim sweep gather "$work/results-local" --out "$work/local.csv"
if ! cmp -s "$work/slurm.parquet" "$work/local.parquet" || ! cmp -s "$work/slurm.csv" "$work/local.csv"; then
  say "FAILED: the gathered tables differ"; exit 1
fi
rows=$(sed -n 's/^sweep gather: \([0-9]*\) cases from 3 shards.*/\1/p' "$work/gather.err")
[ "$rows" = 30 ] || { say "FAILED: '$rows' rows, not 30"; exit 1; }
say "the 3-task array's table equals the local --count 1 table byte for byte: $rows rows, $(head -1 "$work/local.csv" | tr ',' '\n' | wc -l) columns, sha1 $(sha1sum < "$work/local.parquet" | cut -c1-12)"
if python3 -c 'import pyarrow' 2>/dev/null; then
  python3 - "$work/slurm.parquet" <<'EOF'
import sys, pyarrow.parquet as pq
t = pq.read_table(sys.argv[1])
cols = ['sea.regular.amplitude_m', 'sea.direction_deg', 'z_m_std', 'z_m_sig', 'pitch_deg_max', 'bow_starboard_tension_kN_max_over_mbl']
df = t.select(['case_id'] + cols).to_pandas().sort_values(cols[:2]).head(6)
print('slurm test: pyarrow reads the table:', t.num_rows, 'rows x', t.num_columns, 'columns; the first six by input:')
print(df.to_string(index=False))
EOF
fi
ok=1
say "PASSED ($(since "$t0") s in all)"
