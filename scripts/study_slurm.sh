#!/usr/bin/env bash
# Submits a hexafly study (or landscape) to SLURM as a job array of N shards and a merge job
# that starts when every shard has finished (afterok). Run it on the cluster's login node from
# the repository, with hexafly built and OUT on the shared file system:
#
#   scripts/study_slurm.sh N OUT [--time HH:MM:SS] -- study learn --seeds 1-100 --vary target=0.46,0.57,0.71
#
# Extra sbatch options can be given in SBATCH_ARGS (e.g. "--partition=short --account=lab").
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
usage() { echo "usage: $0 N OUT [--time HH:MM:SS] -- study|landscape ARGS..." >&2; exit 2; }
[[ $# -ge 3 ]] || usage
n=$1 out=$2
shift 2
limit=02:00:00
if [[ ${1:-} == --time ]]; then
  limit=$2
  shift 2
fi
[[ ${1:-} == -- ]] || usage
shift
[[ $n =~ ^[1-9][0-9]*$ ]] || { echo "$0: N must be a positive integer, got '$n'" >&2; exit 2; }
command -v sbatch >/dev/null || { echo "$0: sbatch not found: run this on a SLURM login node" >&2; exit 2; }
hexafly=$(realpath "${HEXAFLY:-build/app/hexafly}")
mkdir -p "$out/logs"
out=$(realpath "$out")
args=$(printf '%q ' "$@")
# One array task per shard, one core each; QT_QPA_PLATFORM=offscreen: compute nodes have no display.
array=$(sbatch --parsable ${SBATCH_ARGS:-} --job-name=hexafly-shard --array=1-"$n" --cpus-per-task=1 \
  --time="$limit" --output="$out/logs/shard-%a.log" \
  --wrap="QT_QPA_PLATFORM=offscreen $hexafly --headless $args --threads 1 --quiet --shard \${SLURM_ARRAY_TASK_ID}/$n --out $out/shard-\${SLURM_ARRAY_TASK_ID}")
shards=$(for i in $(seq 1 "$n"); do printf '%s ' "$out/shard-$i"; done)
merge=$(sbatch --parsable ${SBATCH_ARGS:-} --job-name=hexafly-merge --dependency=afterok:"$array" --cpus-per-task=1 \
  --time=00:30:00 --output="$out/logs/merge.log" \
  --wrap="QT_QPA_PLATFORM=offscreen $hexafly --headless merge $shards --out $out/merged")
echo "submitted: shards job $array (array 1-$n), merge job $merge; results in $out/merged"
