#!/usr/bin/env bash
# Renders a `uavtb datagen` dataset on a Slurm cluster (docs/cluster.md):
#
#   deploy/slurm/datagen.sh [--wait] SPEC.yaml OUT NSHARDS [SBATCH_ARG...]
#
# submits a job array of NSHARDS tasks, task i writing shard i/NSHARDS into
# OUT/shards/i, and a merge job that starts once every task succeeded
# (afterok): it joins the shards into OUT/dataset, byte for byte the dataset
# one unsharded `uavtb datagen` run writes, and checks it with
# `uavtb datagen-verify` before it replaces OUT/dataset. OUT must be on a
# filesystem the nodes share. Logs: OUT/logs/.
#
# After a failure, submit the same command again: every shard skips the
# sequences it already finished. UAVTB_SLURM_SHARDS (an array index list,
# e.g. "3,5") resubmits only those shards.
#
# --wait     wait for the merge job; exit 0 only when OUT/dataset is verified
# SBATCH_ARG extra sbatch options for every job (e.g. --account=proj)
#
# Environment: those of common.sh (UAVTB, UAVTB_SLURM_PARTITION, _TIME,
# _CPUS, _MEM, _MAX_PARALLEL, _POLL_S), and
#   UAVTB_DATAGEN_ARGS        extra `uavtb datagen` arguments (e.g. "--seed 7")
#   UAVTB_SLURM_MERGE_TIME    --time of the merge job (default UAVTB_SLURM_TIME)
#   UAVTB_SLURM_SHARDS        the shards to submit (default 0-(NSHARDS-1))
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source-path=SCRIPTDIR source=common.sh
source "$here/common.sh"

usage() {
  echo "usage: $(basename "$0") [--wait] SPEC.yaml OUT NSHARDS [SBATCH_ARG...]" >&2
  exit 2
}

wait_merge=0
if [ "${1:-}" = --wait ]; then
  wait_merge=1
  shift
fi
[ $# -ge 3 ] || usage
[ -f "$1" ] || { echo "$(basename "$0"): no spec file $1" >&2; usage; }
[[ "$3" =~ ^[1-9][0-9]*$ ]] || { echo "$(basename "$0"): NSHARDS must be a positive integer, got '$3'" >&2; usage; }
spec="$(realpath "$1")"
out="$(realpath -m "$2")"
shards="$3"
shift 3
extra=("$@")

uavtb="$(uavtb_binary)"
read -ra datagen_args <<<"${UAVTB_DATAGEN_ARGS:-}"
uavtb_sbatch_args
mkdir -p "$out/shards" "$out/logs"
name="uavtb-datagen-$(basename "$spec" .yaml)"

array_job="$(uavtb_submit "${UAVTB_SBATCH_ARGS[@]}" "${extra[@]}" \
  --job-name="$name" \
  --array="$(uavtb_array_spec "${UAVTB_SLURM_SHARDS:-0-$((shards - 1))}")" \
  --output="$out/logs/shard-%a-%A.log" \
  "$here/datagen_shard.sbatch" "$uavtb" "$spec" "$out" "$shards" "${datagen_args[@]}")"

UAVTB_SLURM_TIME="${UAVTB_SLURM_MERGE_TIME:-${UAVTB_SLURM_TIME:-}}" uavtb_sbatch_args
merge_job="$(uavtb_submit "${UAVTB_SBATCH_ARGS[@]}" "${extra[@]}" \
  --job-name="$name-merge" \
  --dependency="afterok:$array_job" --kill-on-invalid-dep=yes \
  --output="$out/logs/merge-%j.log" \
  "$here/datagen_merge.sbatch" "$uavtb" "$out" "$shards")"

echo "$(date -Is) shards=$array_job merge=$merge_job nshards=$shards spec=$spec" >>"$out/logs/jobs.txt"
echo "shards: job array $array_job (OUT/shards/<i>), merge: job $merge_job (OUT/dataset); OUT=$out"
[ "$wait_merge" = 1 ] || exit 0

uavtb_wait_job "$merge_job"
uavtb_wait_job "$array_job"
failed_shards="$(uavtb_failed_tasks "$array_job")"
if [ -n "$failed_shards" ]; then
  echo "$(basename "$0"): shards that did not complete (TASK STATE REASON), logs $out/logs/shard-<task>-$array_job.log:" >&2
  echo "$failed_shards" >&2
  echo "$(basename "$0"): submit the same command again to resume" >&2
  exit 1
fi
if [ -n "$(uavtb_failed_tasks "$merge_job")" ]; then
  uavtb_die "merge job $merge_job did not complete ($(uavtb_job_states "$merge_job")); log $out/logs/merge-$merge_job.log"
fi
echo "dataset: $out/dataset (verified)"
