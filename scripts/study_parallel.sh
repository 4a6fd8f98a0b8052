#!/usr/bin/env bash
# Runs a hexafly study (or landscape) as N shards with GNU parallel, on this machine's cores
# or on other hosts (--sshlogin, GNU parallel's own syntax), then merges the shard folders
# into exactly what one process writes.
#
#   scripts/study_parallel.sh N OUT [--sshlogin HOSTS] -- study learn --seeds 1-10 --vary target=0.46,0.57
#   scripts/study_parallel.sh 4 results/land -- landscape --step 15
#
# Each shard runs single-threaded (--threads 1): N shards use N cores. With --sshlogin, every
# host needs hexafly at the same path (HEXAFLY, default build/app/hexafly) and OUT on a shared
# file system.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
usage() { echo "usage: $0 N OUT [--sshlogin HOSTS] -- study|landscape ARGS..." >&2; exit 2; }
[[ $# -ge 3 ]] || usage
n=$1 out=$2
shift 2
ssh=()
if [[ ${1:-} == --sshlogin ]]; then
  ssh=(--sshlogin "$2")
  shift 2
fi
[[ ${1:-} == -- ]] || usage
shift
[[ $n =~ ^[1-9][0-9]*$ ]] || { echo "$0: N must be a positive integer, got '$n'" >&2; exit 2; }
command -v parallel >/dev/null || { echo "$0: GNU parallel is missing: apt-get install parallel" >&2; exit 2; }
hexafly=$(realpath "${HEXAFLY:-build/app/hexafly}")
[[ -x $hexafly ]] || { echo "$0: $hexafly is not built (bash scripts/setup.sh)" >&2; exit 2; }
mkdir -p "$out"
out=$(realpath "$out")
# Shard I of N into OUT/shard-I; parallel's exit status is the number of failed shards.
parallel --will-cite --halt now,fail=1 -j "$n" "${ssh[@]}" \
  "$hexafly" --headless "$@" --threads 1 --quiet --shard {}/"$n" --out "$out/shard-{}" ::: $(seq 1 "$n")
shards=()
for i in $(seq 1 "$n"); do shards+=("$out/shard-$i"); done
"$hexafly" --headless merge "${shards[@]}" --out "$out/merged"
