#!/usr/bin/env bash
# Single-node Slurm test of deploy/slurm (docs/cluster.md; `ctest -L slurm`):
#
#   tests/slurm/single_node_test.sh UAVTB DATAGEN_SPEC [TUNE_SPEC]
#
# Starts a private Slurm on this machine in a temporary folder (its own
# munged with its own key and socket, slurmctld and slurmd on free ports,
# no accounting: job states come from squeue while the controller holds the
# jobs), then
#   1. runs `sbatch --wrap hostname` and a 4-task array;
#   2. deploy/slurm/datagen.sh with 4 shards, shard 2 sabotaged (its output
#      folder is a plain file): the script must fail, name task 2 and leave
#      no dataset; then the same command again renders shard 2 only (the
#      others' files stay untouched) and merges;
#   3. checks the merged dataset equals one `uavtb datagen` process's output
#      byte for byte (diff -r);
#   4. with TUNE_SPEC: `uavtb tune --batch-command deploy/slurm/tune_batch.sh`
#      writes the same tune.csv as a local `uavtb tune`.
# Every daemon it started is stopped on exit, and the folder removed.
#
# Exit codes: 0 pass, 1 fail, 2 usage, 77 skipped (not root, or Slurm or
# munge not installed: apt-get install slurm-wlm munge).
set -euo pipefail

if [ $# -lt 2 ] || [ $# -gt 3 ]; then
  echo "usage: $(basename "$0") UAVTB DATAGEN_SPEC [TUNE_SPEC]" >&2
  exit 2
fi
skip() {
  echo "skipped: $*"
  exit 77
}
[ "$(id -u)" -eq 0 ] || skip "slurmd must run as root to start jobs"
for c in munged slurmctld slurmd sbatch squeue sinfo scancel; do
  command -v "$c" >/dev/null || skip "$c not installed (apt-get install slurm-wlm munge)"
done

uavtb="$(realpath "$1")"
spec="$(realpath "$2")"
tune_spec="${3:+$(realpath "$3")}"
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
# Nothing of an enclosing Slurm allocation or of the machine's own cluster.
while read -r v; do unset "$v"; done < <(compgen -e | grep -E '^(SLURM|SBATCH|SALLOC|SRUN)_' || true)

# Under /tmp, not $TMPDIR: munged's socket path must stay short (108 bytes).
tmp="$(mktemp -d /tmp/uavtb_slurm_test.XXXXXX)"
chmod 755 "$tmp"  # munged wants every folder above its socket searchable by all
pids=()
cleanup() {
  local rc=$?
  if [ -n "${SLURM_CONF:-}" ] && [ -n "${pids[*]}" ]; then
    scancel --quiet --user=root >/dev/null 2>&1 || true
    for _ in $(seq 20); do
      [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.5
    done
  fi
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 20); do kill -0 "$pid" 2>/dev/null || break; sleep 0.25; done
    kill -9 "$pid" 2>/dev/null || true
  done
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 77 ]; then
    for log in "$tmp"/datagen/logs/*.log "$tmp"/tune_slurm/batches/logs/*.log \
      "$tmp"/log/slurmctld.log "$tmp"/log/slurmd.log "$tmp"/log/munged.log; do
      [ -f "$log" ] && { echo "--- $log (last lines)"; tail -n 8 "$log"; }
    done
  fi
  rm -rf "$tmp"
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 1' INT TERM
fail() {
  echo "FAIL: $*" >&2
  exit 1
}
step() { echo "[$(date +%T)] $*"; }

# A port nothing listens on (bash's /dev/tcp connects only to a listener).
free_port() {
  local p
  for _ in $(seq 50); do
    p=$((20000 + RANDOM % 40000))
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; then
      echo "$p"
      return
    fi
  done
  fail "no free port found"
}

mkdir -p "$tmp/munge/key" "$tmp/munge/run" "$tmp/state" "$tmp/spool" "$tmp/log"
chmod 700 "$tmp/munge/key"
chmod 755 "$tmp/munge" "$tmp/munge/run"
dd if=/dev/urandom of="$tmp/munge/key/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/key/munge.key"
socket="$tmp/munge/run/munge.socket"
step "munged (socket $socket)"
munged --foreground --socket="$socket" --key-file="$tmp/munge/key/munge.key" \
  --pid-file="$tmp/munge/run/munged.pid" --seed-file="$tmp/munge/key/munged.seed" \
  --log-file="$tmp/log/munged.log" >/dev/null 2>&1 &
pids+=($!)
for _ in $(seq 40); do [ -S "$socket" ] && break; sleep 0.25; done
[ -S "$socket" ] || fail "munged did not create its socket"

node="$(hostname -s)"
ctld_port="$(free_port)"
slurmd_port="$(free_port)"
[ "$ctld_port" != "$slurmd_port" ] || slurmd_port=$((ctld_port + 1))
export SLURM_CONF="$tmp/slurm.conf"
# No accounting (accounting_storage/none): squeue reports finished jobs for
# MinJobAge seconds, which deploy/slurm/common.sh relies on instead of sacct.
cat >"$SLURM_CONF" <<EOF
ClusterName=uavtbtest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
SlurmdParameters=config_overrides
MinJobAge=900
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
# slurmd parses a cgroup.conf beside slurm.conf when there is one (a bad one
# is fatal); with proctrack/linuxproc and task/none above no cgroup plugin
# loads, and nothing is constrained.
cat >"$tmp/cgroup.conf" <<EOF
ConstrainCores=no
ConstrainRAMSpace=no
EOF

step "slurmctld (port $ctld_port), slurmd (port $slurmd_port) on node $node"
slurmctld -D -c -f "$SLURM_CONF" >"$tmp/log/slurmctld.stdout.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$node" >"$tmp/log/slurmd.stdout.log" 2>&1 &
pids+=($!)
state=""
for _ in $(seq 120); do
  state="$(sinfo -h -n "$node" -o %t 2>/dev/null || true)"
  [ "$state" = idle ] && break
  sleep 0.5
done
[ "$state" = idle ] || fail "node $node is '${state:-unknown}', not idle, after 60 s"

step "sbatch --wrap hostname"
timeout 120 sbatch --wait --quiet --output="$tmp/hostname.out" --wrap hostname ||
  fail "the hostname job failed"
[ "$(cat "$tmp/hostname.out")" = "$(hostname)" ] || fail "hostname job wrote '$(cat "$tmp/hostname.out")'"
step "4-task array"
# shellcheck disable=SC2016  # expanded by the job's shell
timeout 120 sbatch --wait --quiet --array=0-3 --output="$tmp/array-%a.out" \
  --wrap 'echo "task $SLURM_ARRAY_TASK_ID"' || fail "the array job failed"
for i in 0 1 2 3; do
  [ "$(cat "$tmp/array-$i.out")" = "task $i" ] || fail "array task $i wrote '$(cat "$tmp/array-$i.out")'"
done

export UAVTB="$uavtb" UAVTB_SLURM_POLL_S=2
out="$tmp/datagen"
step "datagen.sh, 4 shards, shard 2 sabotaged"
mkdir -p "$out/shards"
touch "$out/shards/2"
rc=0
timeout 900 "$repo/deploy/slurm/datagen.sh" --wait "$spec" "$out" 4 >"$tmp/datagen1.out" 2>&1 || rc=$?
cat "$tmp/datagen1.out"
[ "$rc" -eq 1 ] || fail "datagen.sh with a failing shard exited $rc, not 1"
failed="$(grep -E '^[0-9]+ [A-Z_]+( |$)' "$tmp/datagen1.out" || true)"
if ! [[ "$failed" =~ ^2\ FAILED ]] || [ "$(wc -l <<<"$failed")" -ne 1 ]; then
  fail "datagen.sh did not name shard 2, and only it, as failed: '$failed'"
fi
[ ! -e "$out/dataset" ] || fail "a dataset was published although shard 2 failed"
step "datagen.sh again: resume and merge"
rm "$out/shards/2"
finished() { find "$out/shards/0" "$out/shards/1" "$out/shards/3" -type f -printf '%p %T@\n' | sort; }
before="$(finished)"
timeout 900 "$repo/deploy/slurm/datagen.sh" --wait "$spec" "$out" 4 || fail "datagen.sh resubmitted failed"
[ "$(finished)" = "$before" ] || fail "the resubmission rewrote shards that had finished"
step "one-process uavtb datagen"
timeout 900 "$uavtb" datagen "$spec" --out "$tmp/single" -q || fail "uavtb datagen failed"
diff -r "$tmp/single" "$out/dataset" || fail "the merged dataset differs from the one-process run"
"$uavtb" datagen-verify "$out/dataset" || fail "datagen-verify rejects the merged dataset"

if [ -n "$tune_spec" ]; then
  step "uavtb tune, local"
  timeout 900 "$uavtb" tune "$tune_spec" -j 2 --out "$tmp/tune_local" >/dev/null || fail "local tune failed"
  step "uavtb tune --batch-command deploy/slurm/tune_batch.sh"
  timeout 900 "$uavtb" tune "$tune_spec" --out "$tmp/tune_slurm" \
    --batch-command "$repo/deploy/slurm/tune_batch.sh" || fail "tune through Slurm failed"
  cmp "$tmp/tune_local/tune.csv" "$tmp/tune_slurm/tune.csv" || fail "tune.csv differs"
fi
step "pass"
