#!/usr/bin/env bash
# One task of the job array deploy/slurm/datagen.sh submits: writes shard
# $SLURM_ARRAY_TASK_ID of NSHARDS into OUT/shards/$SLURM_ARRAY_TASK_ID.
# `uavtb datagen` resumes there: sequences already finished are skipped.
#
#   sbatch --array=0-(NSHARDS-1) datagen_shard.sbatch UAVTB SPEC OUT NSHARDS [DATAGEN_ARG...]
set -euo pipefail
if [ $# -lt 4 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "usage: sbatch --array=... datagen_shard.sbatch UAVTB SPEC OUT NSHARDS [DATAGEN_ARG...]" >&2
  exit 2
fi
uavtb="$1" spec="$2" out="$3" shards="$4"
shift 4
task="$SLURM_ARRAY_TASK_ID"
echo "datagen shard $task/$shards on $(hostname) (job ${SLURM_JOB_ID:-?})"
exec "$uavtb" datagen "$spec" --out "$out/shards/$task" --shard "$task/$shards" -q "$@"
