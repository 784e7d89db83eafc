#!/usr/bin/env bash
# One task of the job array deploy/slurm/tune_batch.sh submits: runs line
# $SLURM_ARRAY_TASK_ID of a `uavtb tune` batch file (its report.json goes to
# the folder that line names).
#
#   sbatch --array=0-(lines-1) tune_task.sbatch UAVTB TUNE.yaml BATCH_FILE
set -euo pipefail
if [ $# -ne 3 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "usage: sbatch --array=... tune_task.sbatch UAVTB TUNE.yaml BATCH_FILE" >&2
  exit 2
fi
exec "$1" tune-worker "$2" --batch "$3" --task "$SLURM_ARRAY_TASK_ID"
