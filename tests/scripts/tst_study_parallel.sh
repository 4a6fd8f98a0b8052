#!/usr/bin/env bash
# scripts/study_parallel.sh through GNU parallel: two shards merged equal one process
# (study.csv byte for byte, summary.json apart from timing). Skips (exit 77) without parallel.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
hexafly=$1
command -v parallel >/dev/null || { echo "GNU parallel missing: skipped"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
study=(study gaits --cycles 1 --seeds 1-4 --vary period=1.5,1.2)
HEXAFLY=$hexafly bash "$root/scripts/study_parallel.sh" 2 "$tmp/par" -- "${study[@]}" >/dev/null
"$hexafly" --headless "${study[@]}" --threads 1 --quiet --out "$tmp/one" >/dev/null
cmp "$tmp/one/study.csv" "$tmp/par/merged/study.csv"
strip() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); d.pop('timing'); print(json.dumps(d, sort_keys=True))" "$1"; }
strip "$tmp/one/summary.json" > "$tmp/a.json"
strip "$tmp/par/merged/summary.json" > "$tmp/b.json"
cmp "$tmp/a.json" "$tmp/b.json"
[[ -f $tmp/par/shard-1/shard.json && -f $tmp/par/shard-2/shard.json ]]
# A bad shard count is refused before anything runs.
if bash "$root/scripts/study_parallel.sh" x "$tmp/bad" -- "${study[@]}" 2>/dev/null; then exit 1; fi
echo "merged shards equal the single-process study"
