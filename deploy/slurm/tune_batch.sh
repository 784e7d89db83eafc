#!/usr/bin/env bash
# The Slurm batch command of `uavtb tune` (docs/cluster.md):
#
#   uavtb tune TUNE.yaml --out OUT --batch-command "deploy/slurm/tune_batch.sh [SBATCH_ARG...]"
#
# The tune driver calls it as `tune_batch.sh [SBATCH_ARG...] BATCH_FILE`
# with UAVTB and UAVTB_TUNE_SPEC set (scenarios/include/uavtb/scenarios/
# tune.h). It submits one job array with a task per line of the batch file,
# task K running `uavtb tune-worker TUNE.yaml --batch BATCH_FILE --task K`,
# waits for the array (polling squeue, or sacct once the controller has
# forgotten it) and fails, naming the tasks and their logs, unless every task
# completed. Interrupted, it cancels the array. Logs: next to the batch file,
# logs/<batch>-<task>.log. OUT must be on a filesystem the nodes share.
#
# Environment: those of common.sh (UAVTB_SLURM_PARTITION, _TIME, _CPUS,
# _MEM, _MAX_PARALLEL, _POLL_S).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$here/common.sh"

usage() {
  echo "usage: $(basename "$0") [SBATCH_ARG...] BATCH_FILE   (run by uavtb tune --batch-command)" >&2
  exit 2
}
[ $# -ge 1 ] || usage
batch="${*: -1}"
extra=("${@:1:$#-1}")
[ -f "$batch" ] || { echo "$(basename "$0"): no batch file $batch" >&2; usage; }
[ -n "${UAVTB_TUNE_SPEC:-}" ] || { echo "$(basename "$0"): UAVTB_TUNE_SPEC is not set" >&2; usage; }
batch="$(realpath "$batch")"
uavtb="$(uavtb_binary)"
runs="$(wc -l <"$batch")"
[ "$runs" -ge 1 ] || uavtb_die "$batch has no runs"

logs="$(dirname "$batch")/logs"
name="$(basename "$batch" .jsonl)"
mkdir -p "$logs"
uavtb_sbatch_args
job="$(uavtb_submit "${UAVTB_SBATCH_ARGS[@]}" "${extra[@]}" \
  --job-name="uavtb-tune-$name" \
  --array="$(uavtb_array_spec "0-$((runs - 1))")" \
  --output="$logs/$name-%a.log" \
  "$here/tune_task.sbatch" "$uavtb" "$(realpath "$UAVTB_TUNE_SPEC")" "$batch")"
trap 'scancel "$job" 2>/dev/null; exit 1' INT TERM
echo "$(basename "$0"): $name: job array $job, $runs tasks"
uavtb_wait_job "$job"
trap - INT TERM

failed="$(uavtb_failed_tasks "$job")"
if [ -n "$failed" ]; then
  echo "$(basename "$0"): tasks of job $job that did not complete (TASK STATE REASON), logs $logs/$name-<task>.log:" >&2
  echo "$failed" >&2
  exit 1
fi
