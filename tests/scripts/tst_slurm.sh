#!/usr/bin/env bash
# scripts/study_slurm.sh end to end on a real (single-node, loopback) SLURM cluster started
# by scripts/slurm_local.sh: a study as a job array of shards and a merge job, whose merged
# study.csv must equal the same study run in one process. Skips (status 77, with the reason)
# where the daemons cannot start.
#   tst_slurm.sh HEXAFLY SOURCE_DIR
set -euo pipefail
hexafly=$(realpath "$1")
src=$(cd "$2" && pwd -P)
tmp=$(mktemp -d /tmp/hexafly-slurm-XXXXXX)
cleanup() { "$src/scripts/slurm_local.sh" stop "$tmp/cluster" || true; rm -rf "$tmp"; }
trap cleanup EXIT
for p in munged slurmctld slurmd sbatch; do
  command -v "$p" >/dev/null || { echo "skipped: $p is not installed (apt-get install slurmctld slurmd slurm-client munge)"; exit 77; }
done
if ! "$src/scripts/slurm_local.sh" start "$tmp/cluster" > "$tmp/start.log" 2>&1; then
  echo "skipped: the SLURM daemons could not start here:"; cat "$tmp/start.log"; exit 77
fi
export SLURM_CONF=$tmp/cluster/slurm.conf
study=(study walk --seeds 1-6 --duration 2 --vary controller.gait=G1,G3)
HEXAFLY=$hexafly "$src/scripts/study_slurm.sh" 3 "$tmp/out" --time 00:10:00 -- "${study[@]}" > "$tmp/submit.log"
for _ in $(seq 1 180); do
  [[ -f $tmp/out/merged/study.csv ]] && [[ -z $(squeue -h 2>/dev/null) ]] && break
  sleep 1
done
[[ -f $tmp/out/merged/study.csv ]] || { echo "FAIL: no merged study after 180 s"; squeue; tail -n 20 "$tmp"/out/logs/*.log "$tmp"/cluster/*.log; exit 1; }
for i in 1 2 3; do
  [[ -f $tmp/out/shard-$i/shard.json ]] || { echo "FAIL: shard $i has no shard.json"; exit 1; }
done
"$hexafly" --headless "${study[@]}" --threads 2 --quiet --out "$tmp/local" > /dev/null
cmp "$tmp/out/merged/study.csv" "$tmp/local/study.csv" || { echo "FAIL: the merged study differs from one process's"; exit 1; }
echo "slurm: 3 shards and a merge on a local cluster, study.csv equal to one process's ($(($(wc -l < "$tmp/local/study.csv") - 1)) runs)"
