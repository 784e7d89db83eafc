#!/usr/bin/env bash
# The merge job of deploy/slurm/datagen.sh, run after every shard succeeded:
# joins OUT/shards/0 .. OUT/shards/(NSHARDS-1) into a fresh folder, checks it
# with `uavtb datagen-verify` and only then puts it in place as OUT/dataset,
# so OUT/dataset is always a complete, verified dataset (or absent).
#
#   sbatch --dependency=afterok:<array job> datagen_merge.sbatch UAVTB OUT NSHARDS
set -euo pipefail
if [ $# -ne 3 ]; then
  echo "usage: sbatch datagen_merge.sbatch UAVTB OUT NSHARDS" >&2
  exit 2
fi
uavtb="$1" out="$2" shards="$3"
dirs=()
for ((i = 0; i < shards; i++)); do dirs+=("$out/shards/$i"); done
staging="$out/.dataset-${SLURM_JOB_ID:-$$}"
trap 'rm -rf "$staging"' EXIT
rm -rf "$staging"
echo "merging $shards shards into $out/dataset on $(hostname) (job ${SLURM_JOB_ID:-?})"
"$uavtb" datagen-merge --out "$staging" "${dirs[@]}"
"$uavtb" datagen-verify "$staging"
rm -rf "$out/dataset"
mv "$staging" "$out/dataset"
echo "dataset: $out/dataset (verified)"
