# shellcheck shell=bash
# Shared by the deploy/slurm submit scripts (sourced, not run): the sbatch
# options every job gets from the environment, and job-state queries that
# need only squeue (while the controller still holds the job, MinJobAge
# seconds after it ends) or sacct (clusters with accounting).
#
# Environment (all optional; docs/cluster.md):
#   UAVTB                     the uavtb executable, on a filesystem the nodes share
#                             (default: uavtb on PATH)
#   UAVTB_SLURM_PARTITION     --partition of every job
#   UAVTB_SLURM_TIME          --time of every task (Slurm's formats: 30, 1:00:00, 1-0)
#   UAVTB_SLURM_CPUS          --cpus-per-task (default 1)
#   UAVTB_SLURM_MEM           --mem of every task (e.g. 4G)
#   UAVTB_SLURM_MAX_PARALLEL  tasks of an array running at a time (array "%N")
#   UAVTB_SLURM_POLL_S        seconds between state polls while waiting (default 10)
# Slurm's own SBATCH_* variables (SBATCH_ACCOUNT, SBATCH_QOS, ...) apply too.

# Final job states (squeue(1), JOB STATE CODES): a job in any other state may still change.
UAVTB_SLURM_FINAL='^(COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|PREEMPTED|OUT_OF_MEMORY|BOOT_FAIL|DEADLINE)$'

uavtb_die() {
  echo "$(basename "$0"): $*" >&2
  exit 1
}

# The uavtb executable as an absolute path (jobs may start in another folder).
uavtb_binary() {
  local bin="${UAVTB:-uavtb}"
  if [[ "$bin" != */* ]]; then
    bin="$(command -v "$bin")" || uavtb_die "no uavtb on PATH; set UAVTB to the executable"
  fi
  [ -x "$bin" ] || uavtb_die "UAVTB=$bin is not an executable"
  realpath "$bin"
}

# Fills the array UAVTB_SBATCH_ARGS with the options the environment asks for.
uavtb_sbatch_args() {
  UAVTB_SBATCH_ARGS=("--cpus-per-task=${UAVTB_SLURM_CPUS:-1}")
  [ -n "${UAVTB_SLURM_PARTITION:-}" ] && UAVTB_SBATCH_ARGS+=("--partition=$UAVTB_SLURM_PARTITION")
  [ -n "${UAVTB_SLURM_TIME:-}" ] && UAVTB_SBATCH_ARGS+=("--time=$UAVTB_SLURM_TIME")
  [ -n "${UAVTB_SLURM_MEM:-}" ] && UAVTB_SBATCH_ARGS+=("--mem=$UAVTB_SLURM_MEM")
  return 0
}

# An array range "0-(n-1)" with the UAVTB_SLURM_MAX_PARALLEL throttle.
uavtb_array_spec() {
  local spec="$1"
  [ -n "${UAVTB_SLURM_MAX_PARALLEL:-}" ] && spec+="%$UAVTB_SLURM_MAX_PARALLEL"
  echo "$spec"
}

# Submits a job; prints its id. sbatch --parsable prints "id[;cluster]".
uavtb_submit() {
  local out
  out="$(sbatch --parsable "$@")" || uavtb_die "sbatch failed: sbatch $*"
  echo "${out%%;*}"
}

# Prints "TASK STATE REASON" for every task of job $1 ("N/A" as TASK for a
# job that is not an array; a range such as "3-7" for tasks not started yet).
# Nothing when neither squeue nor sacct knows the job.
uavtb_job_states() {
  local id="$1" out
  if out="$(squeue -h -r -t all -j "$id" -o '%K %T %r' 2>/dev/null)" && [ -n "$out" ]; then
    echo "$out"
  elif out="$(sacct -n -X -P -j "$id" -o JobID,State,ExitCode 2>/dev/null)" && [ -n "$out" ]; then
    # "123_4|CANCELLED by 0|0:0" -> "4 CANCELLED exit=0:0"
    awk -F'|' '{ split($2, s, " "); t = $1; sub(/^[^_]*_?/, "", t); if (t == "") t = "N/A";
                 print t, s[1], "exit=" $3 }' <<<"$out"
  fi
}

# Waits until every task of job $1 is in a final state. Fails when the job
# stays unknown for several polls in a row (the controller forgot it and
# there is no accounting).
uavtb_wait_job() {
  local id="$1" states unknown=0
  while :; do
    states="$(uavtb_job_states "$id")"
    if [ -z "$states" ]; then
      unknown=$((unknown + 1))
      [ "$unknown" -ge 6 ] && uavtb_die "job $id: neither squeue nor sacct knows it"
    else
      unknown=0
      awk -v final="$UAVTB_SLURM_FINAL" '$2 !~ final { busy = 1 } END { exit busy }' \
        <<<"$states" && return 0
    fi
    sleep "${UAVTB_SLURM_POLL_S:-10}"
  done
}

# Prints the tasks of job $1 that did not complete ("TASK STATE REASON");
# nothing when all completed.
uavtb_failed_tasks() {
  uavtb_job_states "$1" | awk '$2 != "COMPLETED"'
}
