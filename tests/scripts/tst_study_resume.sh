#!/usr/bin/env bash
# A study killed with SIGKILL in the middle leaves only whole files, and --resume finishes it
# with the same study.csv (byte for byte) and summary.json (apart from timing) as a study that
# ran uninterrupted.
set -euo pipefail
hexafly=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
study=(study gaits --cycles 1 --seeds 1-4 --vary period=1.5,1.2)
"$hexafly" --headless "${study[@]}" --threads 1 --quiet --out "$tmp/one" >/dev/null
rows() { find "$1" -name row.json | wc -l; }
"$hexafly" --headless "${study[@]}" --threads 1 --quiet --out "$tmp/two" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 3000); do
  [[ $(rows "$tmp/two") -ge 3 ]] && break
  sleep 0.01
done
kill -9 "$pid"
wait "$pid" 2>/dev/null || true
done_before=$(rows "$tmp/two")
echo "killed after $done_before of 8 runs"
[[ $done_before -ge 1 && $done_before -lt 8 ]] || { echo "the kill did not land mid-study"; exit 1; }
[[ ! -e $tmp/two/study.csv ]]
# Every file that is there is whole: each JSON file parses, each CSV ends with a newline.
find "$tmp/two" -name '*.json' ! -name '.*' -print0 | xargs -0 -n1 python3 -c "import json,sys; json.load(open(sys.argv[1]))"
find "$tmp/two" -name '*.csv' ! -name '.*' -print0 | xargs -0 -r -n1 sh -c '[ "$(tail -c1 "$1" | od -An -c | tr -d " ")" = "\n" ]' sh
"$hexafly" --headless --resume "$tmp/two" --threads 2 --quiet >/dev/null
cmp "$tmp/one/study.csv" "$tmp/two/study.csv"
strip() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); d.pop('timing'); print(json.dumps(d, sort_keys=True))" "$1"; }
strip "$tmp/one/summary.json" > "$tmp/a.json"
strip "$tmp/two/summary.json" > "$tmp/b.json"
cmp "$tmp/a.json" "$tmp/b.json"
[[ -z $(find "$tmp/two" -name '.*.tmp-*') ]]
# A folder that holds no study is refused with status 2, and is left as it was.
mkdir "$tmp/empty"
set +e
"$hexafly" --headless --resume "$tmp/empty" 2>"$tmp/err"
status=$?
set -e
[[ $status -eq 2 ]] && grep -q "nothing to resume" "$tmp/err" && [[ -z $(ls -A "$tmp/empty") ]]
echo "a killed study resumed to the uninterrupted result"
